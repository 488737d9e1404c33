#version 3.7;
// obj_triangle: flat triangles (vertex order does not matter: the normal is flipped to face the
// ray); the flat grey one at the top left is seen from below with the light above it, so it gets
// ambient light only.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-2, 4, -6> color rgb <1, 1, 1> }
triangle { <-2.5, -1, 0>, <-0.5, -1, 0>, <-1.5, 1.2, 0.5> pigment { color rgb <0.9, 0.3, 0.2> } }
triangle { <0.2, -1, 1>, <0.2, 1, -0.5>, <1.8, 0, 0.3> pigment { color rgb <0.3, 0.8, 0.3> } }
triangle { <1.5, 1.5, 3>, <3.5, 1.5, 3>, <2.5, -0.5, 2> pigment { color rgb <0.8, 0.8, 0.8> } }
triangle { <-3, 1.6, 2>, <-1, 1.6, 2>, <-2, 1.6, 0> pigment { color rgb <0.8, 0.8, 0.8> } }
