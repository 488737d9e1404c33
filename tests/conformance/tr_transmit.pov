#version 3.7;
// tr_transmit: rgbt: transmit lets light through unfiltered by the pigment colour:
// transmit 0.8 on a red ball, transmit 0.4 on a blue one.
// Backdrop: a floor and a wall of coloured stripes with a dark horizontal bar.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.4, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.85, 0.85, 0.8> } }
box { <-5, -1, 3>, <-3, 4, 3.2> pigment { color rgb <0.9, 0.2, 0.2> } }
box { <-3, -1, 3>, <-1, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <-1, -1, 3>, <1, 4, 3.2> pigment { color rgb <0.2, 0.7, 0.2> } }
box { <1, -1, 3>, <3, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <3, -1, 3>, <5, 4, 3.2> pigment { color rgb <0.2, 0.3, 0.9> } }
box { <-5, 0.4, 2.9>, <5, 0.7, 3> pigment { color rgb <0.1, 0.1, 0.1> } }
sphere { <-1.2, 0.2, 0>, 0.9 pigment { color rgbt <1, 0.2, 0.2, 0.8> } }
sphere { <1.2, 0.2, 0>, 0.9 pigment { color rgbt <0.2, 0.3, 1, 0.4> } }
