#version 3.7;
// povc-test: width=240 height=180
// quartic without sturm (POV-Ray's closed-form solver): the piriform and a quartic torus, each
// bounded_by a sphere (rays that miss it miss the shape), and a quartic cylinder clipped by a box.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.2, 0> }
light_source { <5, 10, -5> color rgb 1 }
light_source { <-6, 4, -3> color rgb 0.4 }
plane { y, -1.2 pigment { checker color rgb 1 color rgb 0.3 } }
// piriform: 4x^4 - 4x^3 + y^2 + z^2 = 0
quartic { <4, 0, 0, -4, 0, 0, 0, 0, 0, 0,  0, 0, 0, 0, 0, 0, 0, 0, 0, 0,  0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  0, 0, 1, 0, 0>
  bounded_by { sphere { 0, 2 } } pigment { color rgb <1, 0.4, 0.3> } finish { phong 0.8 phong_size 40 }
  scale 1.4 rotate <0, -30, 20> translate <-2.3, -0.2, 0.5> }
// torus R = 1, r = 0.4
#declare K = 1 - 0.16;
quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, 2*K-4,  0, 0, 0, 0, 0, 0, 0, 0, 0, 0,  1, 0, 0, 2, 0, 2*K, 0, 0, 0, 0,  1, 0, 2*K-4, 0, K*K>
  bounded_by { sphere { 0, 1.41 } } pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.5 }
  rotate <-60, 0, 0> translate <0.2, 0.4, 0.5> }
// quartic cylinder: x^2 y^2 + 0.01 x^2 + y^2 z^2 + 0.01 z^2 - 0.01 = 0 (infinite along y)
quartic { <0, 0, 0, 0, 1, 0, 0, 0, 0, 0.01,  0, 0, 0, 0, 0, 0, 0, 0, 0, 0,  0, 0, 0, 1, 0, 0, 0, 0, 0, 0,  0, 0, 0.01, 0, -0.01>
  clipped_by { box { <-1, -1.2, -1>, <1, 1.5, 1> } } bounded_by { clipped_by }
  pigment { color rgb <0.9, 0.9, 0.5> } finish { phong 0.5 } translate <2.4, 0, 0.8> }
