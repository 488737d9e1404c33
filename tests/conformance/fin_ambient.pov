#version 3.7;
// fin_ambient: ambient_light rgb <0.4,0.5,1> times each object's ambient: a float (0.1, 0.5, 1) or
// a colour; one dim light only.
global_settings { assumed_gamma 1.0 ambient_light rgb <0.4, 0.5, 1> }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 5, -5> color rgb <0.3, 0.3, 0.3> }
sphere { <-2.2, 0, 0>, 0.7 pigment { color rgb <1, 0.8, 0.6> } finish { ambient 0.1 } }
sphere { <-0.7, 0, 0>, 0.7 pigment { color rgb <1, 0.8, 0.6> } finish { ambient 0.5 } }
sphere { <0.8, 0, 0>, 0.7 pigment { color rgb <1, 0.8, 0.6> } finish { ambient 1 } }
sphere { <2.3, 0, 0>, 0.7 pigment { color rgb <1, 0.8, 0.6> } finish { ambient rgb <1, 0.2, 0> } }
