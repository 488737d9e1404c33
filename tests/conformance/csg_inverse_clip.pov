#version 3.7;
// povc-test: width=240 height=180
// csg_inverse_clip: clipped_by (a sphere clipped by a box: open, inside visible; a plane
// clipped by a sphere: a disc), inverse inside an intersection (a box minus a sphere written
// without difference), and clipped_by before a transform (the clip moves with the object).
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.3, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.85, 0.85, 0.8> } }
box { <-5, -1, 3>, <-3, 4, 3.2> pigment { color rgb <0.9, 0.2, 0.2> } }
box { <-3, -1, 3>, <-1, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <-1, -1, 3>, <1, 4, 3.2> pigment { color rgb <0.2, 0.7, 0.2> } }
box { <1, -1, 3>, <3, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <3, -1, 3>, <5, 4, 3.2> pigment { color rgb <0.2, 0.3, 0.9> } }
box { <-5, 1.2, 2.9>, <5, 1.5, 3> pigment { color rgb <0.1, 0.1, 0.1> } }
sphere {
  0, 0.8
  clipped_by { box { <-1, -1, -1>, <1, 0.3, 1> } }
  pigment { color rgb <0.9, 0.6, 0.2> }
  translate <-2, 0, 0>
}
plane { <0, 1, -0.3>, 0 clipped_by { sphere { 0, 0.7 } } pigment { color rgb <0.3, 0.7, 0.9> } translate <0, -0.5, 1> }
intersection {
  box { -0.6, 0.6 }
  sphere { <0.6, 0.6, -0.6>, 0.5 inverse }
  pigment { color rgb <0.5, 0.9, 0.4> }
  rotate 20*y
  translate <0, 0.2, 0>
}
cylinder {
  <0, -0.7, 0>, <0, 0.7, 0>, 0.5
  clipped_by { plane { x, 0.2 } }
  pigment { color rgb <0.9, 0.4, 0.8> }
  rotate 60*y
  translate <2, 0.1, 0>
}
