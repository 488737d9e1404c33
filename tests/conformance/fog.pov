#version 3.7;
// fog: constant fog (distance, a colour with filter) over a checkered floor and balls at several
// depths, the sky behind taking the whole fog colour.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb <1, 1, 1> }
fog { distance 8 color rgbf <0.6, 0.72, 0.8, 0.3> }
plane { y, -1 pigment { checker color rgb <0.9, 0.2, 0.1> color rgb <0.9, 0.9, 0.9> } }
sphere { <-1.5, 0, 0>, 1 pigment { color rgb <0.1, 0.5, 0.1> } }
sphere { <1.5, 0, 6>, 1 pigment { color rgb <0.1, 0.1, 0.6> } }
sphere { <4, 0, 20>, 1 pigment { color rgb <0.8, 0.8, 0.1> } }
