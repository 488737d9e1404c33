#version 3.7;
// quadric_hyperboloid: a hyperboloid of one sheet x^2 - y^2 + z^2 = 0.3 (infinite), seen from the side.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0, 0> }
light_source { <-5, 5, -5> color rgb <1, 1, 1> }
quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.3 pigment { color rgb <0.8, 0.6, 0.3> } }
