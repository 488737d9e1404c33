#version 3.7;
// fin_brilliance: brilliance 0.3, 1, 3 and 8 (the diffuse term is (N.L)^brilliance).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
sphere { <-2.2, 0, 0>, 0.7 pigment { color rgb <0.4, 0.8, 0.9> } finish { diffuse 0.9 brilliance 0.3 } }
sphere { <-0.7, 0, 0>, 0.7 pigment { color rgb <0.4, 0.8, 0.9> } finish { diffuse 0.9 brilliance 1 } }
sphere { <0.8, 0, 0>, 0.7 pigment { color rgb <0.4, 0.8, 0.9> } finish { diffuse 0.9 brilliance 3 } }
sphere { <2.3, 0, 0>, 0.7 pigment { color rgb <0.4, 0.8, 0.9> } finish { diffuse 0.9 brilliance 8 } }
