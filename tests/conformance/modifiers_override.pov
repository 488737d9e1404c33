#version 3.7;
// modifiers_override: a later modifier of a kind overrides an earlier one (pigment after pigment,
// finish items after finish items, texture then pigment); transforms all apply, in order.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 0.7 pigment { color rgb <1, 0, 0> } pigment { color rgb <0.2, 0.8, 0.2> } translate -2*x }
sphere { <0, 0, 0>, 0.7 pigment { color rgb <0.3, 0.5, 0.9> } finish { phong 1 phong_size 5 } finish { phong 0 } translate -0.7*x }
sphere { <0, 0, 0>, 0.7 texture { pigment { color rgb <0.9, 0.9, 0.9> } finish { ambient 0.5 } } pigment { color rgb <0.9, 0.5, 0.1> } translate 0.7*x }
sphere { <0, 0, 0>, 0.7 pigment { color rgb <0.8, 0.3, 0.8> } translate x scale <1, 0.6, 1> translate x }
