#version 3.7;
// povc-test: width=240 height=180
// csg_union: a union's pigment and transforms reach the children that have none; a child's
// own pigment wins; a nested union and a declared union used twice with object { }.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.5, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.85, 0.85, 0.8> } }
box { <-5, -1, 3>, <-3, 4, 3.2> pigment { color rgb <0.9, 0.2, 0.2> } }
box { <-3, -1, 3>, <-1, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <-1, -1, 3>, <1, 4, 3.2> pigment { color rgb <0.2, 0.7, 0.2> } }
box { <1, -1, 3>, <3, 4, 3.2> pigment { color rgb <0.95, 0.95, 0.95> } }
box { <3, -1, 3>, <5, 4, 3.2> pigment { color rgb <0.2, 0.3, 0.9> } }
box { <-5, 1.2, 2.9>, <5, 1.5, 3> pigment { color rgb <0.1, 0.1, 0.1> } }
#declare Pair = union {
  sphere { <-0.4, 0, 0>, 0.35 }
  sphere { <0.4, 0, 0>, 0.35 pigment { color rgb <1, 0.9, 0.1> } }
  union { box { <-0.2, 0.3, -0.2>, <0.2, 0.7, 0.2> } cylinder { <0, 0.7, 0>, <0, 1.1, 0>, 0.1 } }
  pigment { color rgb <0.9, 0.3, 0.6> }
}
object { Pair translate <-1.5, -0.3, 0> }
object { Pair rotate 30*y scale 1.3 translate <1.4, -0.2, 0.5> pigment { color rgb <0.3, 0.8, 0.9> } }
