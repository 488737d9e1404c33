#version 3.7;
// pat_warp: warp { turbulence } with octaves, omega and lambda, warp { repeat } with offset
// and flip, warp { black_hole } with strength, falloff, inverse and repeat; warps and
// transforms in their written order (a scale before a warp, a rotate after it) and a warp
// with the classic turbulence after it.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -6> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare Stripes = color_map { [0 rgb <0.9, 0.9, 0.2>] [0.5 rgb <0.9, 0.9, 0.2>] [0.5 rgb <0.1, 0.2, 0.6>] [1 rgb <0.1, 0.2, 0.6>] };
plane { z, 1.5 pigment { gradient x color_map { Stripes } scale 0.5 warp { black_hole <0.5, 0.5, 0>, 0.9 strength 1.5 falloff 1.5 repeat <2, 2, 0> } rotate z*10 } }
sphere { <-2.1, 0, 0>, 1 pigment { gradient y color_map { Stripes } scale 0.4 warp { turbulence <0.6, 0.3, 0.4> octaves 3 omega 0.6 lambda 2.5 } rotate z*30 } }
sphere { <0, 0, 0>, 1 pigment { checker rgb <1, 1, 1> rgb <0.8, 0.1, 0.1> scale 0.3 warp { repeat x*0.5 offset <0, 0.3, 0.1> flip x } warp { black_hole <0, 0, 0>, 0.6 inverse } turbulence 0.2 } }
box { <1.2, -1, -0.5>, <3.2, 1, 0.5> pigment { onion color_map { Stripes } scale 0.3 warp { repeat y*0.6 flip <0, 1, 0> } translate <2.2, 0, 0> } }
