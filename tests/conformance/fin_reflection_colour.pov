#version 3.7;
// fin_reflection_colour: reflection given as colours: a red-tinted mirror and a cyan-tinted one.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.2, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.7, 0.7, 0.7> } }
sphere { <-1.1, 0, 0>, 1 pigment { color rgb 0 } finish { diffuse 0 reflection rgb <1, 0.3, 0.3> } }
sphere { <1.1, 0, 0>, 1 pigment { color rgb 0.1 } finish { reflection <0.2, 0.9, 0.9> } }
box { <-3, -1, 2>, <-1, 2, 2.5> pigment { color rgb <1, 1, 1> } }
box { <1, -1, 2>, <3, 2, 2.5> pigment { color rgb <0.9, 0.8, 0.2> } }
sphere { <0, -0.6, -1.6>, 0.4 pigment { color rgb <0.2, 0.8, 0.2> } }
