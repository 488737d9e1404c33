#version 3.7;
// fin_reflection: reflection as a float: a full mirror ball (reflection 1, diffuse 0) and a
// half mirror (reflection 0.5) among coloured balls above a floor.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.2, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.6, 0.6, 0.6> } }
sphere { <-1, 0, 0>, 1 pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
sphere { <1.3, -0.2, 0.3>, 0.8 pigment { color rgb <0.9, 0.3, 0.3> } finish { reflection 0.5 } }
sphere { <0.3, -0.6, -1.6>, 0.4 pigment { color rgb <0.2, 0.8, 0.2> } }
sphere { <-2.6, -0.5, -1.2>, 0.5 pigment { color rgb <0.2, 0.4, 0.9> } }
box { <-1, -1, 2>, <2, 2, 2.5> pigment { color rgb <0.9, 0.8, 0.2> } }
