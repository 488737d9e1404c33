#version 3.7;
// light_default_colour: a light_source written without a colour. POV-Ray 3.7.0.10 gives such a
// light no colour at all (black: it lights nothing), so only the dim grey light on the right
// and the ambient term show.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <-3, 5, -4> }
light_source { <4, 2, -3> color rgb 0.3 }
plane { y, -1 pigment { color rgb <0.7, 0.7, 0.7> } }
sphere { <0, 0, 0>, 1 pigment { color rgb <0.9, 0.6, 0.3> } }
