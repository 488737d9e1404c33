#version 3.7;
// light_coloured: three coloured lights (red, green, blue) on a white ball over a white floor: the
// three shadows take the colours of the lights that still reach them.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <-4, 6, -2> color rgb <1, 0, 0> }
light_source { <0, 6, 3> color rgb <0, 1, 0> }
light_source { <4, 6, -2> color rgb <0, 0, 1> }
plane { y, -1 pigment { color rgb <1, 1, 1> } }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 1, 1> } }
