#version 3.7;
// povc-test: width=240 height=180
// text with timrom.ttf: serifs of quadratic pieces, kerning (AV, Wa), seen from the side and above.
global_settings { assumed_gamma 1.0 }
camera { location <1.6, 1.2, -3.2> look_at <1.6, 0.3, 0> }
light_source { <-3, 6, -8> color rgb 1 }
light_source { <6, 2, -4> color rgb 0.4 }
plane { y, -0.01 pigment { color rgb 0.8 } }
text { ttf "timrom.ttf" "AVWay?" 0.4, 0 pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.6 } rotate <0, -15, 0> }
