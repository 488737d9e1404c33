#version 3.7;
// povc-test: width=240 height=180
// Lathes with each spline kind (one with sturm) and surfaces of revolution, closed and open; trace/shape/lathe.cpp, sor.cpp.
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
light_source { <5, 15, -8> color rgb 1 }
light_source { <-8, 6, -3> color rgb 0.5 }
plane { y, 0 pigment { color rgb 0.6 } }
lathe { linear_spline 5, <0, 0>, <1, 0>, <1.2, 1>, <0.5, 1.5>, <0, 2.5>
  pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.6 } translate <-4, 0, 0> }
lathe { quadratic_spline 6, <0, -0.5>, <0, 0>, <1, 0.2>, <0.6, 1>, <1, 2>, <0.8, 2.5>
  pigment { color rgb <0.2, 0.7, 1> } translate <-1.5, 0, 0> }
lathe { cubic_spline 7, <0, -1>, <0.2, 0>, <1, 0.5>, <0.4, 1.2>, <0.9, 2>, <0.2, 2.5>, <0, 3>
  pigment { color rgb <0.3, 1, 0.3> } translate <1, 0, 0> }
lathe { bezier_spline 8, <0.8, 0>, <1.6, 0.3>, <1.4, 1.2>, <0.8, 1.5>, <0.8, 1.5>, <0.3, 1.8>, <1.2, 2.4>, <0.8, 2.8>
  sturm pigment { color rgb <1, 1, 0.3> } translate <3.5, 0, 0> }
sor { 7, <0, 0>, <0.6, 0>, <0.9, 0.6>, <0.4, 1.2>, <0.6, 1.8>, <0.8, 2.2>, <0.2, 2.6>
  pigment { color rgb <1, 0.3, 0.8> } translate <-2.5, 0, -3> }
sor { 6, <0, 0>, <0.7, 0.1>, <0.5, 0.8>, <0.9, 1.4>, <0.4, 2>, <0, 2.5> open
  pigment { color rgb <0.6, 0.3, 1> } rotate <0, 0, -30> translate <1.5, 0.8, -3> }
