#version 3.7;
// povc-test: width=240 height=180
// poly: a sphere of order 2 (squashed), a torus of order 4 with sturm at a slant, and a cubic
// (a sphere times a plane's distance, x + 2) cut from a box: inside is where it is below 0.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> }
light_source { <5, 10, -5> color rgb 1 }
light_source { <-6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.3 } }
// x^2 + y^2 + z^2 - 1, scaled
poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.6 } scale <0.8, 0.6, 0.8> translate <-2, -0.2, 0.5> }
// torus R = 1, r = 0.3: (x^2+y^2+z^2+R^2-r^2)^2 - 4R^2(x^2+z^2)
#declare K = 1 - 0.09;
poly { 4, <1, 0, 0, 0, 2, 0, 0, 2, 0, 2*K-4,  0, 0, 0, 0, 0, 0, 0, 0, 0, 0,  1, 0, 0, 2, 0, 2*K, 0, 0, 0, 0,  1, 0, 2*K-4, 0, K*K>
  sturm pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.5 } rotate <-50, 20, 0> translate <0.4, 0.4, 0> }
// a box with a ball-shaped cubic bite: (x^2+y^2+z^2-1)(x+2) < 0 near the box
difference {
  box { <-0.8, -1, -0.8>, <0.8, 0.6, 0.8> }
  cubic { <1, 0, 0, 2, 1, 0, 0, 1, 0, -1,  0, 0, 2, 0, 0, 0, 0, 2, 0, -2> translate <0.6, 0.6, -0.6> scale 0.9 }
  pigment { color rgb <0.4, 0.9, 0.4> }
  translate <2.1, 0, 1>
}
