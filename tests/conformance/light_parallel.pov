#version 3.7;
// light_parallel: a parallel light (every ray along point_at - position, shadows of equal size
// whatever the distance) beside a point light placed at the same spot.
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> }
light_source { <2, 4, -1> color rgb <1, 0.9, 0.7> parallel point_at <0, 0, 1> }
light_source { <2, 4, -1> color rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { color rgb 1 } }
box { <-3, 0, -1>, <-2.5, 3, -0.5> pigment { color rgb <1, 0.3, 0.3> } }
sphere { <0.5, 1, 1.5>, 1 pigment { color rgb <0.3, 1, 0.3> } finish { phong 0.6 } }
cylinder { <3, 0, 2>, <3, 2.5, 2>, 0.4 pigment { color rgb <0.4, 0.4, 1> } }
