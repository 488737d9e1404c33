#version 3.7;
// povc-test: width=240 height=180
// csg_merge_glass: glass spheres overlapping, as a merge (no inner surfaces) on the left and
// as a union (inner surfaces, each sphere its own interior) on the right, before the stripes.
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0, 1, -5> look_at <0, 0.4, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.85, 0.85, 0.8> } }
box { <-5, -1, 3>, <-3, 4, 3.2> pigment { color rgb <0.9, 0.2, 0.2> } }
box { <-3, -1, 3>, <-1, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <-1, -1, 3>, <1, 4, 3.2> pigment { color rgb <0.2, 0.7, 0.2> } }
box { <1, -1, 3>, <3, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <3, -1, 3>, <5, 4, 3.2> pigment { color rgb <0.2, 0.3, 0.9> } }
box { <-5, 1.2, 2.9>, <5, 1.5, 3> pigment { color rgb <0.1, 0.1, 0.1> } }
#declare Glass = texture { pigment { color rgbf <0.95, 1, 0.95, 0.9> } finish { ambient 0 diffuse 0.1 phong 0.6 } }
merge {
  sphere { <-0.45, 0, 0>, 0.6 }
  sphere { <0.45, 0, 0>, 0.6 }
  texture { Glass }
  interior { ior 1.5 }
  translate <-1.3, 0.4, 0>
}
union {
  sphere { <-0.45, 0, 0>, 0.6 }
  sphere { <0.45, 0, 0>, 0.6 }
  texture { Glass }
  interior { ior 1.5 }
  translate <1.3, 0.4, 0>
}
