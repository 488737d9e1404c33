#version 3.7;
// cam_cylinder2: a cylinder 2 camera of angle 120 (POV-Ray's cylinder projections), in the
// scene of cam_ultra_wide_angle.
global_settings { assumed_gamma 1.0 }
camera { cylinder 2 angle 120 location <0, 1.5, -4> look_at <0, 1, 0> }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.31, 0.42, 0.71> }
plane { y, 0 pigment { color rgb <1, 0.9, 0.8> } }
sphere { <-3 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 - 3 / 6, 0.6, 0.5 + 3 / 6> } }
sphere { <-2 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 - 2 / 6, 0.6, 0.5 + 2 / 6> } }
sphere { <-1 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 - 1 / 6, 0.6, 0.5 + 1 / 6> } }
sphere { <0 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 + 0 / 6, 0.6, 0.5 - 0 / 6> } }
sphere { <1 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 + 1 / 6, 0.6, 0.5 - 1 / 6> } }
sphere { <2 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 + 2 / 6, 0.6, 0.5 - 2 / 6> } }
sphere { <3 * 1.2, 0.5, 1>, 0.5 pigment { color rgb <0.5 + 3 / 6, 0.6, 0.5 - 3 / 6> } }
box { <-1, 0, 4>, <1, 2.5, 4.5> pigment { color rgb <1, 0.3, 0.3> } }
box { <-6, 0, -6>, <-5.5, 3, 6> pigment { color rgb <0.3, 1, 0.3> } }
