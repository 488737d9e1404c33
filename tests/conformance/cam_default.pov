#version 3.7;
// cam_default: no camera statement: POV-Ray's default camera at the origin looking along +z,
// right <1.33,0,0>, up y. The axes set is moved 4 units in front of it.
// The axes set: white ball at the origin, red box on +x, green cylinder on +y, blue cone on +z,
// small yellow ball on -x.
global_settings { assumed_gamma 1.0 }
light_source { <-3, 6, -5> color rgb <1, 1, 1> }
light_source { <5, 4, 1> color rgb <0.4, 0.4, 0.4> }
sphere { <0, 0, 0>, 0.5 pigment { color rgb 1 } translate <0.2, -0.4, 4> }
box { <0.7, -0.3, -0.3>, <1.9, 0.3, 0.3> pigment { color rgb <0.9, 0.15, 0.1> } translate <0.2, -0.4, 4> }
cylinder { <0, 0.7, 0>, <0, 1.9, 0>, 0.25 pigment { color rgb <0.15, 0.8, 0.15> } translate <0.2, -0.4, 4> }
cone { <0, 0, 0.7>, 0.4, <0, 0, 2.2>, 0 pigment { color rgb <0.15, 0.3, 0.95> } translate <0.2, -0.4, 4> }
sphere { <-1.1, -0.2, 0>, 0.3 pigment { color rgb <0.9, 0.8, 0.1> } translate <0.2, -0.4, 4> }
