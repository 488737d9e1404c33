#version 3.7;
// povc-test: width=240 height=180
// csg_difference: a box with a sphere and a cylinder taken out (the inner faces take the cut
// objects' pigments), a difference inside a difference, and a difference with a plane.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.2, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.85, 0.85, 0.8> } }
box { <-5, -1, 3>, <-3, 4, 3.2> pigment { color rgb <0.9, 0.2, 0.2> } }
box { <-3, -1, 3>, <-1, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <-1, -1, 3>, <1, 4, 3.2> pigment { color rgb <0.2, 0.7, 0.2> } }
box { <1, -1, 3>, <3, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <3, -1, 3>, <5, 4, 3.2> pigment { color rgb <0.2, 0.3, 0.9> } }
box { <-5, 1.2, 2.9>, <5, 1.5, 3> pigment { color rgb <0.1, 0.1, 0.1> } }
difference {
  box { -0.8, 0.8 pigment { color rgb <0.9, 0.9, 0.3> } }
  sphere { <0, 0, -0.8>, 0.6 pigment { color rgb <0.9, 0.2, 0.2> } }
  cylinder { <-1, 0.4, 0>, <1, 0.4, 0>, 0.25 }
  pigment { color rgb <0.3, 0.4, 0.9> }
  rotate 25*y
  translate <-1.9, 0, 0>
}
difference {
  sphere { 0, 0.9 }
  difference { box { -0.5, 0.5 } sphere { 0, 0.6 } }
  pigment { color rgb <0.4, 0.9, 0.5> }
  rotate <30, 40, 0>
}
difference {
  cone { <0, -0.9, 0>, 0.8, <0, 0.9, 0>, 0.1 }
  plane { <0, 1, -1>, -0.1 }
  pigment { color rgb <0.8, 0.5, 0.9> }
  translate <1.9, 0, 0>
}
