#version 3.7;
// pat_tiling: POV-Ray's tilings 1 to 15 of the x-z plane, each on a tile of the floor seen from
// above, through one colour map that shows each tiling's kinds of tile and their borders.
// povc-test: width=320 height=192
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right <10, 0, 0> up <0, 0, 6> }
light_source { <0, 20, 0> color rgb 1 }
#declare M = color_map {
  [0 rgb <1, 0.2, 0.1>] [0.3 rgb <1, 0.9, 0.7>] [0.33 rgb <0.1, 0.1, 0.1>]
  [0.34 rgb <0.1, 0.5, 1>] [0.63 rgb <0.8, 1, 1>] [0.66 rgb <0.1, 0.1, 0.1>]
  [0.67 rgb <0.2, 0.8, 0.2>] [0.97 rgb <1, 1, 0.6>] [1 rgb <0, 0, 0>] }
#declare N = 1;
#while (N <= 15)
  #declare C = mod(N - 1, 5);
  #declare R = div(N - 1, 5);
  box { <-5 + 2 * C, -1, 1 - 2 * R>, <-3.05 + 2 * C, 0, 2.95 - 2 * R>
    pigment { tiling N color_map { M } scale 0.3 translate <-4 + 2 * C, 0, 2 - 2 * R> }
    finish { ambient 1 diffuse 0 }
  }
  #declare N = N + 1;
#end
