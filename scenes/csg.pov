// CSG and patterns: a die made as a difference (a rounded cube, an intersection of a box and a
// sphere, with its pips taken out), a glass lens (an intersection of two spheres), a merge of
// glass spheres, on a checkered floor under a gradient sky.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.2, -6.5> look_at <0, 1.2, 0> angle 50 }
light_source { <-5, 9, -7> color rgb <1, 0.97, 0.9> area_light 1.5*x, 1.5*z, 3, 3 adaptive 1 }
light_source { <6, 4, -4> color rgb 0.3 shadowless }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.85, 0.8>] [0.4 rgb <0.35, 0.5, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.35 scale 0.75 } finish { reflection 0.1 } }

#macro Pip(P) sphere { P, 0.17 } #end
difference {
  intersection { box { -1, 1 } sphere { 0, 1.38 } }
  Pip(<0, 0, -1.05>)                                                    // one
  Pip(<1.05, 0.45, 0.45>) Pip(<1.05, -0.45, -0.45>)                     // two
  Pip(<-0.45, 1.05, -0.45>) Pip(<0, 1.05, 0>) Pip(<0.45, 1.05, 0.45>)   // three
  pigment { color rgb <0.85, 0.1, 0.1> }
  finish { phong 0.6 reflection 0.05 }
  scale 0.6 rotate <0, -25, 0> translate <-1.6, 0.6, 0.3>
}
intersection {
  sphere { <0, 0, -0.9>, 1.3 }
  sphere { <0, 0, 0.9>, 1.3 }
  pigment { color rgbf <0.95, 1, 0.97, 0.92> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 120 reflection 0.05 }
  interior { ior 1.5 }
  rotate <0, 20, 0> translate <0.3, 0.85, 0.6>
}
merge {
  sphere { <0, 0.45, 0>, 0.45 }
  sphere { <0.45, 0.45, 0.2>, 0.4 }
  sphere { <0.2, 0.85, 0.1>, 0.35 }
  pigment { color rgbf <0.7, 0.85, 1, 0.85> }
  finish { ambient 0 diffuse 0.1 phong 0.7 }
  interior { ior 1.33 }
  translate <1.7, 0, -0.6>
}
union {
  cylinder { <0, 0, 0>, <0, 0.9, 0>, 0.08 }
  sphere { <0, 0.9, 0>, 0.16 }
  pigment { gradient y color_map { [0 Gold] [1 Orange] } scale 0.9 }
  finish { phong 0.4 }
  translate <-0.3, 0, -1.6>
}
