#version 3.7;
// cam_vectors: explicit direction, up and right, written out of POV-Ray's order (they are
// applied in a fixed order): a longer direction zooms in, a longer up squashes vertically.
// The axes set: white ball at the origin, red box on +x, green cylinder on +y, blue cone on +z,
// small yellow ball on -x.
global_settings { assumed_gamma 1.0 }
camera { up <0, 1.3, 0> location <0.6, 0.6, -4> direction <0, 0, 1.6> right <1.33, 0, 0> }
light_source { <-3, 6, -5> color rgb <1, 1, 1> }
light_source { <5, 4, 1> color rgb <0.4, 0.4, 0.4> }
sphere { <0, 0, 0>, 0.5 pigment { color rgb 1 } }
box { <0.7, -0.3, -0.3>, <1.9, 0.3, 0.3> pigment { color rgb <0.9, 0.15, 0.1> } }
cylinder { <0, 0.7, 0>, <0, 1.9, 0>, 0.25 pigment { color rgb <0.15, 0.8, 0.15> } }
cone { <0, 0, 0.7>, 0.4, <0, 0, 2.2>, 0 pigment { color rgb <0.15, 0.3, 0.95> } }
sphere { <-1.1, -0.2, 0>, 0.3 pigment { color rgb <0.9, 0.8, 0.1> } }
