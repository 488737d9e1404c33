#version 3.7;
// light_shadowless: a shadowless light (POV-Ray's fill light: no shadow, no highlight) beside a
// normal one on shiny balls: only the normal light casts shadows and makes highlights.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> }
light_source { <-5, 6, -3> color rgb <0.9, 0.6, 0.3> shadowless }
light_source { <4, 5, -4> color rgb <0.3, 0.5, 0.8> }
plane { y, -1 pigment { color rgb 1 } }
sphere { <-1.2, 0, 0>, 1 pigment { color rgb <1, 1, 1> } finish { phong 0.8 phong_size 30 } }
sphere { <1.3, -0.2, 0.5>, 0.8 pigment { color rgb <1, 0.8, 0.6> } finish { specular 0.6 roughness 0.02 } }
