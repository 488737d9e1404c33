#version 3.7;
// pat_fractal: mandel (the default map, exponent 3 and 7), julia with an interior type, magnet
// 1 and 2 in both forms, and exterior types 0, 2, 6 and 7.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare F = finish { ambient 0.5 diffuse 0.5 }
#declare M = color_map { [0 rgb <0, 0, 0.3>] [0.3 rgb <1, 0.5, 0>] [0.6 rgb <1, 1, 0.6>] [1 rgb <1, 1, 1>] }
box { <-2.8, 0.8, -0.3>, <-1, 2.2, 0.1> pigment { mandel 30 scale 0.6 translate <-1.6, 1.5, 0> } finish { F } }
box { <-0.9, 0.8, -0.3>, <0.9, 2.2, 0.1> pigment { mandel 25 exponent 3 color_map { M } scale 0.6 translate <0, 1.5, 0> } finish { F } }
box { <1, 0.8, -0.3>, <2.8, 2.2, 0.1> pigment { mandel 20 exponent 7 exterior 6, 0.2 color_map { M } scale 0.7 translate <1.9, 1.5, 0> } finish { F } }
box { <-2.8, -0.7, -0.3>, <-1, 0.7, 0.1> pigment { julia <0.353, 0.288>, 30 interior 1, 1 color_map { M } scale 0.6 translate <-1.9, 0, 0> } finish { F } }
box { <-0.9, -0.7, -0.3>, <0.9, 0.7, 0.1> pigment { julia <-0.7, 0.27>, 40 exponent 4 exterior 7, 5 color_map { M } scale 0.6 } finish { F } }
box { <1, -0.7, -0.3>, <2.8, 0.7, 0.1> pigment { magnet 1 mandel 40 interior 2, 0.5 color_map { M } scale 0.5 translate <1.2, 0, 0> } finish { F } }
box { <-2.8, -2.2, -0.3>, <-0.05, -0.8, 0.1> pigment { magnet 2 mandel 30 exterior 2, 0.3 color_map { M } scale 0.5 translate <-1, -1.5, 0> } finish { F } }
box { <0.05, -2.2, -0.3>, <2.8, -0.8, 0.1> pigment { magnet 1 julia <1.5, 0.2>, 30 exterior 0, 0.7 interior 6, 0.3 color_map { M } scale 0.5 translate <1.4, -1.5, 0> } finish { F } }
