#version 3.7;
// obj_cylinder_open: open cylinders; the inside wall is seen through the missing caps.
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -4> look_at <0, 0, 0> }
light_source { <-3, 8, -2> color rgb <1, 1, 1> }
cylinder { <-1, -1, 0>, <-1, 1, 0>, 0.9 open pigment { color rgb <0.9, 0.8, 0.3> } }
cylinder { <1.2, -0.5, -1>, <1.4, 0.5, 1.5>, 0.6 open pigment { color rgb <0.4, 0.6, 0.9> } }
