#version 3.7;
// fin_specular: specular highlights (Blinn): specular 1 with roughness 0.3, 0.05 (default) and
// specular 0.6 with roughness 0.01; two lights.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4.5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
light_source { <4, -1, -4> color rgb <0.5, 0.5, 0.6> }
sphere { <-1.8, 0, 0>, 0.85 pigment { color rgb <0.1, 0.2, 0.6> } finish { specular 1 roughness 0.3 } }
sphere { <0, 0, 0>, 0.85 pigment { color rgb <0.1, 0.2, 0.6> } finish { specular 1 } }
sphere { <1.8, 0, 0>, 0.85 pigment { color rgb <0.1, 0.2, 0.6> } finish { specular 0.6 roughness 0.01 } }
