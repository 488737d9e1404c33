#version 3.7;
// pat_checker: checker with two colours (floor, scaled), with two full pigments (a nested
// checker), the default colours (blue and green), and the object's transform moving its texture.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.3, 0> }
light_source { <-4, 8, -6> color rgb <1, 1, 1> }
plane { y, -1 pigment { checker color rgb <0.9, 0.9, 0.8>, color rgb <0.2, 0.3, 0.5> scale 0.75 } }
sphere { <0, 0, 0>, 1 pigment { checker pigment { color rgb <1, 0.2, 0.1> } pigment { checker color rgb <1, 1, 0> color rgb <0, 0.6, 0.2> scale 0.25 } scale 0.5 } translate <-1.6, 0.1, 0> }
box { <-0.8, -1, -0.8>, <0.8, 0.6, 0.8> pigment { checker } scale 0.8 rotate y*30 translate <1.6, 0, 0.3> }
