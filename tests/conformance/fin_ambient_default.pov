#version 3.7;
// fin_ambient_default: no ambient_light given and no light at all: POV-Ray's ambient_light is
// white, so each ball shows ambient * pigment (default ambient 0.1 on the left).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
sphere { <-1.6, 0, 0>, 0.7 pigment { color rgb <1, 0.5, 0.2> } }
sphere { <0, 0, 0>, 0.7 pigment { color rgb <1, 0.5, 0.2> } finish { ambient 0.4 } }
sphere { <1.6, 0, 0>, 0.7 pigment { color rgb <0.2, 0.5, 1> } finish { ambient 0.8 } }
