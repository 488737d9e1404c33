#version 3.7;
// pat_tiling3: POV-Ray's tiling 24 (dodecagons, hexagons and two colours of squares) and the
// Penrose tilings 25 (pentagons, stars, boats, diamonds), 26 (kites and darts) and 27 (rhombs),
// about the origin and far from it.
// povc-test: width=320 height=192
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right <8, 0, 0> up <0, 0, 4.8> }
light_source { <0, 20, 0> color rgb 1 }
#declare M = color_map {
  [0 rgb <1, 0.2, 0.1>] [0.19 rgb <1, 0.9, 0.7>] [0.2 rgb <0.1, 0.5, 1>] [0.39 rgb <0.8, 1, 1>]
  [0.4 rgb <0.2, 0.8, 0.2>] [0.49 rgb <1, 1, 0.6>] [0.51 rgb <0.6, 0.1, 0.6>] [0.59 rgb <1, 0.7, 1>]
  [0.6 rgb <0.9, 0.5, 0>] [0.79 rgb <0.3, 0.2, 0>] [0.8 rgb <0.2, 0.2, 0.2>] [1 rgb <1, 1, 1>] }
box { <-4, -1, 0.05>, <-1.38, 0, 2.4> pigment { tiling 24 color_map { M } scale 0.25 } finish { ambient 1 diffuse 0 } }
box { <-1.33, -1, 0.05>, <1.33, 0, 2.4> pigment { tiling 26 color_map { M } scale 0.6 translate <0, 0, 1.2> } finish { ambient 1 diffuse 0 } }
box { <1.38, -1, 0.05>, <4, 0, 2.4> pigment { tiling 27 color_map { M } scale 0.5 translate <2.7, 0, 1.2> } finish { ambient 1 diffuse 0 } }
box { <-4, -1, -2.4>, <-1.38, 0, -0.05> pigment { tiling 26 color_map { M } scale 0.3 translate <-20, 0, -15> } finish { ambient 1 diffuse 0 } }
box { <-1.33, -1, -2.4>, <1.33, 0, -0.05> pigment { tiling 25 color_map { M } scale 0.5 translate <0, 0, -1.2> } finish { ambient 1 diffuse 0 } }
box { <1.38, -1, -2.4>, <4, 0, -0.05> pigment { tiling 27 color_map { M } scale 0.3 translate <31, 0, 12> } finish { ambient 1 diffuse 0 } }
