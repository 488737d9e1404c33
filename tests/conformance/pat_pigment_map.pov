#version 3.7;
// pat_pigment_map: a pigment_map blending patterned pigments (a checker and a declared
// gradient), a declared texture with a patterned pigment used through #declare and overridden
// by object { NAME pigment { ... } }, and a texture's own scale.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare Stripes = pigment { gradient y color_map { [0 rgb <1, 0.9, 0>] [0.5 rgb <1, 0.9, 0>] [0.5 rgb <0.1, 0.1, 0.5>] [1 rgb <0.1, 0.1, 0.5>] } scale 0.3 };
#declare Tex = texture { pigment { checker color rgb <1, 1, 1> color rgb <0.8, 0.1, 0.1> scale 0.4 } finish { phong 0.5 } };
#declare Ball = sphere { <0, 0, 0>, 1 texture { Tex } };
box { <-4, -1.2, 1.2>, <4, 3, 1.3> pigment { gradient x pigment_map { [0.2 checker color rgb <0, 0.5, 0> color rgb <1, 1, 1> scale 0.25] [0.8 Stripes] } scale 4 translate -2*x } }
object { Ball translate <-2.2, 0, 0> }
object { Ball pigment { Stripes rotate z*45 } }
sphere { <0, 0, 0>, 1 texture { pigment { checker color rgb <0.2, 0.8, 0.3> color rgb <0.1, 0.1, 0.1> } scale 0.5 } translate <2.2, 0, 0> }
