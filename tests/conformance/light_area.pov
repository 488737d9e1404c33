#version 3.7;
// light_area: area lights without jitter: a 5x5 grid (every point sampled), a 4x3 grid with
// adaptive 1 (subdivided only where its corners disagree), soft shadows of a box and a ball.
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -8> look_at <0, 0.5, 0> }
light_source { <-3, 5, -2> color rgb <0.8, 0.6, 0.4> area_light <2, 0, 0>, <0, 0, 2>, 5, 5 }
light_source { <3, 6, -1> color rgb <0.4, 0.6, 0.8> area_light <3, 0, 0>, <0, 1, 2>, 4, 3 adaptive 1 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-1, 1, 0>, 1 pigment { color rgb 1 } finish { phong 0.4 } }
box { <1, 0, 0.5>, <2, 1.5, 1.5> pigment { color rgb <1, 0.9, 0.8> } }
