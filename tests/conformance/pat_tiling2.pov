#version 3.7;
// pat_tiling2: POV-Ray's tilings 16 to 23 (hexagons with squares and triangles, rectangle
// pairs, the two hexagon-triangle twists, squares with triangles, the dodecagon tilings) of
// the x-z plane seen from above, through one colour map that shows each kind of tile.
// povc-test: width=320 height=192
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right <8, 0, 0> up <0, 0, 4.8> }
light_source { <0, 20, 0> color rgb 1 }
#declare M = color_map {
  [0 rgb <1, 0.2, 0.1>] [0.16 rgb <1, 0.9, 0.7>] [0.17 rgb <0.1, 0.5, 1>] [0.33 rgb <0.8, 1, 1>]
  [0.34 rgb <0.2, 0.8, 0.2>] [0.5 rgb <1, 1, 0.6>] [0.51 rgb <0.6, 0.1, 0.6>] [0.66 rgb <1, 0.7, 1>]
  [0.67 rgb <0.9, 0.5, 0>] [0.83 rgb <0.3, 0.2, 0>] [0.84 rgb <0.2, 0.2, 0.2>] [1 rgb <1, 1, 1>] }
#declare N = 16;
#while (N <= 23)
  #declare C = mod(N - 16, 4);
  #declare R = div(N - 16, 4);
  box { <-4 + 2 * C, -1, 0.05 - 2.4 * R>, <-2.05 + 2 * C, 0, 2.35 - 2.4 * R>
    pigment { tiling N color_map { M } scale 0.22 translate <-3 + 2 * C, 0, 1.2 - 2.4 * R> }
    finish { ambient 1 diffuse 0 }
  }
  #declare N = N + 1;
#end
