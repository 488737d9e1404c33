#version 3.7;
// cam_orthographic_angle: orthographic with angle 50 (the view's width at the look_at point is
// what a perspective camera of that angle sees there), and explicit up and right with a
// translate: the view is exactly right by up, with no rescaling.
// povc-test: width=200 height=100
global_settings { assumed_gamma 1.0 }
camera { orthographic angle 50 location <1, 4, -8> look_at <0, 0.5, 0> right 2*x up y }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, 0 pigment { color rgb <1, 0.9, 0.8> } }
sphere { <-1.5, 0.6, -1>, 0.6 pigment { color rgb <1, 0.3, 0.3> } }
sphere { <0, 0.6, 1>, 0.6 pigment { color rgb <0.3, 1, 0.3> } finish { phong 0.6 } }
sphere { <1.5, 0.6, 3>, 0.6 pigment { color rgb <0.3, 0.3, 1> } }
