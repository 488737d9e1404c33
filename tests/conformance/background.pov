#version 3.7;
// background: rays that hit nothing return the background colour, also when reflected by the
// mirror ball.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 5, -5> color rgb <1, 1, 1> }
background { color rgb <0.25, 0.35, 0.6> }
sphere { <-1.1, 0, 0>, 0.9 pigment { color rgb <0.9, 0.7, 0.2> } }
sphere { <1.1, 0, 0>, 0.9 pigment { color rgb 0 } finish { diffuse 0 reflection 0.8 } }
