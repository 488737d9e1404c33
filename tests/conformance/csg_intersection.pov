#version 3.7;
// povc-test: width=240 height=180
// csg_intersection: a sphere cut by a box (the lens of both), a plane cutting a cylinder (an
// infinite child bounded by a finite one), and three crossed cylinders.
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
intersection {
  sphere { 0, 1 }
  box { <-0.6, -2, -2>, <2, 0.7, 2> }
  pigment { color rgb <0.9, 0.5, 0.2> }
  translate <-2, 0, 0>
}
intersection {
  cylinder { <0, -1, 0>, <0, 1.5, 0>, 0.6 }
  plane { <1, 1, -1>, 0.2 }
  pigment { color rgb <0.3, 0.8, 0.4> }
}
intersection {
  cylinder { -x, x, 0.6 }
  cylinder { -y, y, 0.6 }
  cylinder { -z, z, 0.6 }
  pigment { color rgb <0.4, 0.5, 1> }
  rotate <20, 30, 0>
  translate <2, 0, 0>
}
