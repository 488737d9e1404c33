#version 3.7;
// quadric_ellipsoid: x^2/4 + y^2 + z^2 = 1, and a sphere of radius 0.6 at <1.6,0.9,-0.5> written
// with the linear terms G, H, I and J.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
quadric { <0.25, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 pigment { color rgb <0.9, 0.4, 0.3> } }
quadric { <1, 1, 1>, <0, 0, 0>, <-3.2, -1.8, 1>, 3.26 pigment { color rgb <0.3, 0.7, 0.9> } }
