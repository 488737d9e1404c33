#version 3.7;
// quadric_cylinder: infinite cylinders as quadrics: x^2 + z^2 = 0.25 (upright), and one along
// <1,1,0> written with the cross term D (xy).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -6> look_at <0, 0, 0> }
light_source { <-4, 5, -6> color rgb <1, 1, 1> }
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.25 pigment { color rgb <0.9, 0.5, 0.3> } translate <-1.5, 0, 1> }
quadric { <0.5, 0.5, 1>, <-1, 0, 0>, <0, 0, 0>, -0.09 pigment { color rgb <0.3, 0.6, 0.9> } }
