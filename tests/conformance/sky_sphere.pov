#version 3.7;
// sky_sphere: a sky_sphere with a gradient y pigment (and a rotate), seen directly and in a
// mirror ball; no light needed for the sky itself.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0.5, 0> angle 80 }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
sky_sphere { pigment { gradient y color_map { [0 rgb <1, 0.8, 0.6>] [0.3 rgb <0.3, 0.5, 1>] [1 rgb <0, 0, 0.3>] } } rotate z*10 }
sphere { <0, 0, 0>, 1 pigment { color rgb <0.1, 0.1, 0.1> } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
plane { y, -1 pigment { checker color rgb <0.8, 0.8, 0.8> color rgb <0.3, 0.3, 0.3> } }
