#version 3.7;
// cam_fisheye_default_vectors: a fisheye of angle 150 with the default right (1.33) and up: POV-Ray
// 3.7 scales the picture's circle by their lengths, so a wider right shows less of it.
global_settings { assumed_gamma 1.0 }
camera { fisheye angle 150 location <0, 1.5, -4> look_at <0, 1, 0> }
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
