#version 3.7;
// colour_rgb_operand: `rgb` takes the whole expression after it, as POV-Ray parses it:
// rgb 0.2 + 0.3 is rgb 0.5 (opaque grey), not (rgb 0.2) + 0.3 (which would promote 0.3 to
// all five channels and make the sphere transparent).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 4, -5> color rgb <1, 1, 1> }
background { color rgb <0.1, 0.3, 0.6> }
sphere { <-1.1, 0, 0>, 1 pigment { rgb 0.2 + 0.3 } }
sphere { <1.1, 0, 0>, 1 pigment { rgb <0.1, 0.2, 0.3> * 2 + <0.3, 0.2, 0.1> } }
