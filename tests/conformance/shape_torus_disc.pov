#version 3.7;
// povc-test: width=240 height=180
// Torus and disc (with a hole, tilted), sturm and not: trace/shape/torus.cpp, disc.cpp.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <5, 10, -5> color rgb 1 }
light_source { <-5, 3, -5> color rgb 0.4 }
torus { 1.2, 0.4 pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.8 } rotate <-30, 0, 20> translate <-1, 0.4, 0> }
torus { 0.8, 0.3 sturm pigment { color rgb <0.3, 0.6, 1> } rotate <60, 30, 0> translate <1.6, 0.3, 0.5> }
disc { <0, -0.5, 0>, <0, 1, 0>, 3, 1 pigment { color rgb <0.4, 0.9, 0.4> } }
disc { <0, 1, 3>, <0.2, 0.3, -1>, 1.5 pigment { color rgb 1 } }
