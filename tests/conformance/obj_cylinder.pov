#version 3.7;
// obj_cylinder: closed cylinders, one upright (top cap visible), one along a slanted axis.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <-4, 6, -4> color rgb <1, 1, 1> }
cylinder { <-1.2, -1, 0>, <-1.2, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.3> } }
cylinder { <0.5, -0.8, -1>, <2, 1, 1.5>, 0.4 pigment { color rgb <0.3, 0.8, 0.4> } }
