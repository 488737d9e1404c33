#version 3.7;
// povc-test: width=240 height=180
// A torus cut from a box, a glass torus, a sphere cut by a disc (inside: the side opposite its normal).
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <5, 10, -5> color rgb 1 }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.2 } }
difference { box { <-2, -0.3, -2>, <2, 0.3, 2> } torus { 1.2, 0.5 } pigment { color rgb <1, 0.6, 0.2> } translate <-1.5,0,1> }
torus { 1, 0.45 pigment { color rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 } interior { ior 1.5 } rotate <-40, 0, 0> translate <1.2, 0.3, 0> }
intersection { sphere { 0, 1.3 } disc { 0, <1,1,0>, 2 } pigment { color rgb <0.3,0.5,1> } translate <0, 1, 2> }
