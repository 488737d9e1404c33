#version 3.7;
// pat_shapes: the geometric patterns with a map: onion, spherical, cylindrical, planar, radial
// (frequency 6), boxed, leopard; each on a ball, with a scale.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
sphere { <-3, 1.6, 0>, 1.2 pigment { onion color_map { [0 rgb <1, 0.3, 0.1>] [1 rgb <0.1, 0.2, 1>] } scale 0.7 translate <-3, 1.6, 0> } }
sphere { <0, 1.6, 0>, 1.2 pigment { spherical color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <1, 1, 0.5>] } scale 1.3 translate <0, 1.6, -1.2> } }
sphere { <3, 1.6, 0>, 1.2 pigment { cylindrical color_map { [0 rgb <0, 0.4, 0>] [0.5 rgb <1, 1, 1>] [1 rgb <0.8, 0, 0.4>] } scale 0.9 translate <3, 0, 0> } }
sphere { <-3, -1.4, 0>, 1.2 pigment { planar color_map { [0 rgb <0.2, 0.2, 0.2>] [1 rgb <1, 0.6, 0>] } scale 0.8 translate <0, -1.4, 0> } }
sphere { <0, -1.4, 0>, 1.2 pigment { radial frequency 6 color_map { [0 rgb <1, 1, 1>] [0.5 rgb <1, 1, 1>] [0.5 rgb <0.1, 0.3, 0.8>] [1 rgb <0.1, 0.3, 0.8>] } rotate x*-90 translate <0, -1.4, 0> } }
sphere { <3, -1.4, 0>, 1.2 pigment { boxed color_map { [0 rgb <0, 0, 0.3>] [1 rgb <0.3, 1, 0.8>] } scale 1.1 translate <3, -1.4, -0.6> } }
plane { z, 2 pigment { leopard color_map { [0 rgb <0.8, 0.7, 0.5>] [0.2 rgb <0.3, 0.2, 0.1>] [1 rgb <0, 0, 0>] } scale 0.2 } }
