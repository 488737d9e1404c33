#version 3.7;
// quadric_cross_terms: quadrics using E (xz) and F (yz): a cylinder along <1,0,1>,
// and an elliptic cylinder along <0,1,1>, both infinite.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -7> look_at <0, 0, 0> }
light_source { <-4, 6, -6> color rgb <1, 1, 1> }
quadric { <0.5, 1, 0.5>, <0, -1, 0>, <0, 0, 0>, -0.16 pigment { color rgb <0.9, 0.3, 0.5> } translate <0, -1.2, 0> }
quadric { <1, 0.5, 0.5>, <0, 0, -1>, <0, 0, 0>, -0.12 pigment { color rgb <0.4, 0.9, 0.5> } translate <1.8, 0, 0> }
