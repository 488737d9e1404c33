#version 3.7;
// gamma_assumed: assumed_gamma 2.2, as 76 of POV-Ray's sample scenes have it: POV-Ray 3.7
// renders in linear colour and writes each channel to the power 2.2 / File_Gamma (here 1.0).
global_settings { assumed_gamma 2.2 }
camera { location <0, 1.5, -5> look_at <0, 0.5, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
light_source { <5, 3, -4> color rgb <0.3, 0.35, 0.4> }
plane { y, -1 pigment { color rgb <0.6, 0.6, 0.55> } }
sphere { <-1.2, 0.3, 0>, 0.9 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <0.4, -1, -0.5>, <1.6, 0.6, 0.7> pigment { color rgb <0.3, 0.6, 0.9> } finish { ambient 0.2 } }
