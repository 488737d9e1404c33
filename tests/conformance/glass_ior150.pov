#version 3.7;
// glass_ior150: a glass ball, ior 1.5, clear filter 0.9.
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
sphere { <0, 0.3, 0>, 1.1 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
