#version 3.7;
// cam_orthographic: an orthographic camera without up or right: POV-Ray sizes the view so that
// it is as wide at the look_at point as a perspective camera's; parallel rays, so equal balls at
// different depths look the same size.
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 3, -6> look_at <0, 0.5, 0> }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, 0 pigment { color rgb <1, 0.9, 0.8> } }
sphere { <-1.5, 0.6, -1>, 0.6 pigment { color rgb <1, 0.3, 0.3> } }
sphere { <0, 0.6, 1>, 0.6 pigment { color rgb <0.3, 1, 0.3> } }
sphere { <1.5, 0.6, 3>, 0.6 pigment { color rgb <0.3, 0.3, 1> } }
box { <-3, 0, 4>, <3, 2, 4.5> pigment { color rgb 0.8 } }
