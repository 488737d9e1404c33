#version 3.7;
// obj_plane: planes; the floor's normal is not unit length (<0,3,0>, -1 is the plane y = -1),
// the back wall is written with a negative normal and distance (-z, -6 is z = 6).
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> }
light_source { <-3, 5, -4> color rgb <1, 1, 1> }
plane { <0, 3, 0>, -1 pigment { color rgb <0.8, 0.8, 0.7> } }
plane { -z, -6 pigment { color rgb <0.4, 0.6, 0.9> } }
sphere { <0, -0.5, 0>, 0.5 pigment { color rgb <0.9, 0.2, 0.2> } }
