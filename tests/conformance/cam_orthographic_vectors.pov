#version 3.7;
// cam_orthographic_vectors: orthographic with its own up and right (the view is 4 by 3 units,
// no rescaling), then rotated and moved by its transforms.
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> up 3*y right 4*x look_at <0, 0, 0> rotate <30, 20, 0> translate <0, 0.5, 0> }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, 0 pigment { color rgb <1, 0.9, 0.8> } }
sphere { <-1, 0.6, 0>, 0.6 pigment { color rgb <1, 0.3, 0.3> } }
box { <0.3, 0, -0.5>, <1.3, 1, 0.5> pigment { color rgb <0.3, 0.3, 1> } }
