#version 3.7;
// quadric_paraboloid: the bowl y + 1 = x^2 + z^2 (infinite), seen from inside it, above its bottom,
// with a ball sitting in it.
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -2.5> look_at <0, 0, 0> }
light_source { <-2, 9, -1> color rgb <1, 1, 1> }
quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, -1 pigment { color rgb <0.5, 0.8, 0.4> } }
sphere { <0.5, 0, 0.5>, 0.6 pigment { color rgb <0.9, 0.3, 0.2> } }
