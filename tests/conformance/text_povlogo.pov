#version 3.7;
// povc-test: width=240 height=180
// povlogo.ttf: 'P' is the logo, the other characters its glyph 0; internal 0 is the same font.
global_settings { assumed_gamma 1.0 }
camera { location <0.8, 0.6, -2.2> look_at <0.8, 0.45, 0> }
light_source { <-3, 5, -6> color rgb 1 }
light_source { <4, 0, -3> color rgb 0.3 }
text { ttf "povlogo.ttf" "P" 0.3, 0 pigment { color rgb <1, 0.8, 0.3> } finish { phong 0.5 } rotate <0, 20, 0> }
text { internal 0 "Px" 0.1, 0 pigment { color rgb <0.5, 0.7, 1> } scale 0.5 translate <0.9, 0.1, -0.2> }
