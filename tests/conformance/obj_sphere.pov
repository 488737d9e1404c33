#version 3.7;
// obj_sphere: spheres, one white light, default finish; the nearer sphere hides part of the far one.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <-4, 5, -6> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1.1 pigment { color rgb <0.9, 0.45, 0.1> } }
sphere { <1.3, 0.7, 2>, 0.9 pigment { color rgb <0.2, 0.5, 0.9> } }
sphere { <-1.2, -0.7, -1>, 0.35 pigment { color rgb <0.3, 0.9, 0.3> } }
