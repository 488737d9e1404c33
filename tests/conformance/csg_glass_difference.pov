#version 3.7;
// povc-test: width=240 height=180
// csg_glass_difference: refraction through CSG glass: a glass box with a ball taken out (the
// ray leaves the glass through the inverted sphere), a glass lens (an intersection) and the
// shadows they cast (filtered through the right surfaces).
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.85, 0.85, 0.8> } }
box { <-5, -1, 3>, <-3, 4, 3.2> pigment { color rgb <0.9, 0.2, 0.2> } }
box { <-3, -1, 3>, <-1, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <-1, -1, 3>, <1, 4, 3.2> pigment { color rgb <0.2, 0.7, 0.2> } }
box { <1, -1, 3>, <3, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <3, -1, 3>, <5, 4, 3.2> pigment { color rgb <0.2, 0.3, 0.9> } }
box { <-5, 1.2, 2.9>, <5, 1.5, 3> pigment { color rgb <0.1, 0.1, 0.1> } }
difference {
  box { -0.7, 0.7 }
  sphere { <0, 0, -0.7>, 0.55 }
  pigment { color rgbf <0.9, 0.95, 1, 0.85> }
  finish { ambient 0 diffuse 0.1 }
  interior { ior 1.45 }
  rotate 20*y
  translate <-1.2, 0.2, 0>
}
intersection {
  sphere { <0, 0, -0.7>, 1 }
  sphere { <0, 0, 0.7>, 1 }
  pigment { color rgbf <1, 0.95, 0.9, 0.9> }
  finish { ambient 0 diffuse 0.1 phong 0.5 }
  interior { ior 1.6 }
  rotate <0, 30, 0>
  translate <1.3, 0.3, 0>
}
