#version 3.7;
// cam_last_wins: two cameras; the last one is used.
// The axes set: white ball at the origin, red box on +x, green cylinder on +y, blue cone on +z,
// small yellow ball on -x.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <-3, 6, -5> color rgb <1, 1, 1> }
light_source { <5, 4, 1> color rgb <0.4, 0.4, 0.4> }
sphere { <0, 0, 0>, 0.5 pigment { color rgb 1 } }
box { <0.7, -0.3, -0.3>, <1.9, 0.3, 0.3> pigment { color rgb <0.9, 0.15, 0.1> } }
cylinder { <0, 0.7, 0>, <0, 1.9, 0>, 0.25 pigment { color rgb <0.15, 0.8, 0.15> } }
cone { <0, 0, 0.7>, 0.4, <0, 0, 2.2>, 0 pigment { color rgb <0.15, 0.3, 0.95> } }
sphere { <-1.1, -0.2, 0>, 0.3 pigment { color rgb <0.9, 0.8, 0.1> } }
camera { location <-2.5, 2.5, -3> look_at <0.3, 0.5, 0.3> }
