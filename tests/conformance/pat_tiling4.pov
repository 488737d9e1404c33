#version 3.7;
// pat_tiling4: POV-Ray's Penrose tiling 25 (pentagons of three kinds, stars, boats and
// diamonds, a sixth of the map each) about the origin, and far from it at two scales.
// povc-test: width=320 height=192
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right <8, 0, 0> up <0, 0, 4.8> }
light_source { <0, 20, 0> color rgb 1 }
#declare M = color_map {
  [0 rgb <1, 0.2, 0.1>] [0.16 rgb <1, 0.9, 0.7>] [0.17 rgb <0.1, 0.5, 1>] [0.33 rgb <0.8, 1, 1>]
  [0.34 rgb <0.2, 0.8, 0.2>] [0.5 rgb <1, 1, 0.6>] [0.51 rgb <0.6, 0.1, 0.6>] [0.66 rgb <1, 0.7, 1>]
  [0.67 rgb <0.9, 0.5, 0>] [0.83 rgb <0.3, 0.2, 0>] [0.84 rgb <0.2, 0.2, 0.2>] [1 rgb <1, 1, 1>] }
box { <-4, -1, -2.4>, <-0.02, 0, 2.4> pigment { tiling 25 color_map { M } scale 0.8 translate <-2, 0, 0> } finish { ambient 1 diffuse 0 } }
box { <0.02, -1, 0.02>, <4, 0, 2.4> pigment { tiling 25 color_map { M } scale 0.25 translate <-13, 0, 21> } finish { ambient 1 diffuse 0 } }
box { <0.02, -1, -2.4>, <4, 0, -0.02> pigment { tiling 25 color_map { M } scale 0.12 translate <40, 0, -7> } finish { ambient 1 diffuse 0 } }
