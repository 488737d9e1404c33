#version 3.7;
// light_transform: a light moved by its own transforms (rotate, then translate) lights the ball
// from the right and above, as the shadow shows.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <0, 0, -5> color rgb <1, 1, 1> rotate y*-70 translate <0, 4, 0> }
plane { y, -1 pigment { color rgb <0.7, 0.7, 0.7> } }
sphere { <0, 0, 0>, 1 pigment { color rgb <0.3, 0.6, 0.9> } }
