#version 3.7;
// cam_fisheye: a fisheye camera of angle 180 (a circle of the half-space ahead; black outside
// it) looking along a row of coloured balls over a floor.
global_settings { assumed_gamma 1.0 }
camera { fisheye angle 180 location <0, 1.5, -4> look_at <0, 1, 0> right x up y }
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
