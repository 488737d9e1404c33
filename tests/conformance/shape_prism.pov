#version 3.7;
// povc-test: width=240 height=180
// Prisms: linear, quadratic, cubic and bezier splines with sub-curves (holes), conic sweeps, an open prism; trace/shape/prism.cpp.
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -12> look_at <0, 0, 0> angle 50 }
light_source { <5, 15, -8> color rgb 1 }
light_source { <-8, 6, -3> color rgb 0.5 }
plane { y, -0.01 pigment { color rgb 0.6 } }
prism { linear_spline 0, 1, 10, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>
  pigment { color rgb <1, 0.5, 0.2> } scale 0.4 translate <-5, 0, 0> }
prism { quadratic_spline 0, 1, 12, <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <2,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>
  pigment { color rgb <0.2, 0.7, 1> } scale 0.4 translate <-1.5, 0, 0> }
prism { cubic_spline 0, 1, 14, <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <-1,1>, <2,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>, <0,2>
  pigment { color rgb <0.3, 1, 0.3> } scale 0.4 translate <2, 0, 0> }
prism { bezier_spline 0, 2, 8, <0,0>, <1,-1>, <2,1>, <3,0>, <3,0>, <2,3>, <1,3>, <0,0>
  pigment { color rgb <1, 1, 0.3> } translate <4, 0, -3> }
prism { conic_sweep linear_spline 0.25, 1.0, 5, <1,1>, <-1,1>, <-1,-1>, <1,-1>, <1,1>
  rotate 180*x translate y pigment { color rgb <1, 0.3, 0.8> } scale 2 translate <-2, 0, -4> }
prism { conic_sweep cubic_spline 0.3, 1.0, 7, <1,0>, <1,1>, <-1,1>, <-1,-1>, <1,-1>, <1,1>, <-1,1>
  rotate 180*x translate y pigment { color rgb <0.6, 0.3, 1> } scale 1.5 translate <1.5, 0, -4.5> }
prism { linear_spline 0, 0.5, 4, <0,0>, <1,0>, <0.5,1>, <0,0> open pigment { color rgb 1 } translate <-5,0,-4> }
