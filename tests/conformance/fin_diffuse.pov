#version 3.7;
// fin_diffuse: diffuse 0, 0.3, 0.6 (the default) and 1 with ambient 0.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
sphere { <-2.2, 0, 0>, 0.7 pigment { color rgb <0.9, 0.7, 0.3> } finish { ambient 0 diffuse 0 } }
sphere { <-0.7, 0, 0>, 0.7 pigment { color rgb <0.9, 0.7, 0.3> } finish { ambient 0 diffuse 0.3 } }
sphere { <0.8, 0, 0>, 0.7 pigment { color rgb <0.9, 0.7, 0.3> } finish { ambient 0 } }
sphere { <2.3, 0, 0>, 0.7 pigment { color rgb <0.9, 0.7, 0.3> } finish { ambient 0 diffuse 1 } }
