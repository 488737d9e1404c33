#version 3.7;
// obj_double_illuminate: lights behind thin surfaces and behind no_shadow balls: the ones with
// double_illuminate are lit on the side the camera sees (diffuse by |N.L|), the others dark.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.3, 0> }
light_source { <0, 3, 6> color rgb <1, 1, 1> }
light_source { <-4, 5, -6> color rgb 0.2 }
plane { y, -1 pigment { color rgb 0.6 } }
triangle { <-3, -1, 0>, <-0.2, -1, 0>, <-1.6, 2, 0> pigment { color rgb <0.9, 0.5, 0.2> } double_illuminate }
triangle { <0.2, -1, 0>, <3, -1, 0>, <1.6, 2, 0> pigment { color rgb <0.9, 0.5, 0.2> } }
sphere { <-1, -0.5, -2>, 0.5 pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.8 } no_shadow double_illuminate }
sphere { <1, -0.5, -2>, 0.5 pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.8 } no_shadow }
