#version 3.7;
// fin_reflection_variable: reflection { MIN, MAX falloff F exponent E metallic M } and the old
// reflection_exponent: a range by the angle (falloff 1 and 3), exponent, metallic tinting by the
// pigment, each on a ball over a checkered floor with a striped wall behind.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.3, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
plane { y, -1 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.6> } }
plane { z, 4 pigment { gradient x color_map { [0 rgb <0.9, 0.5, 0.1>] [1 rgb <0.1, 0.7, 0.3>] } } }
sphere { <-2.1, 0, 0>, 0.9 pigment { color rgb 0.1 } finish { reflection { 0.05, 1 } } }
sphere { <0, 0, 0>, 0.9 pigment { color rgb 0.1 } finish { reflection { 0.0 1.0 falloff 3 exponent 0.6 } } }
sphere { <2.1, 0, 0>, 0.9 pigment { color rgb <0.9, 0.6, 0.2> }
         finish { ambient 0 diffuse 0.2 reflection { 0.8 metallic } } }
sphere { <-1, -0.55, -1.8>, 0.45 pigment { color rgb <0.8, 0.2, 0.2> }
         finish { reflection 0.7 reflection_exponent 2 } }
sphere { <1, -0.55, -1.8>, 0.45 pigment { color rgb <0.2, 0.2, 0.8> }
         finish { reflection { rgb <0.1, 0.2, 0.1>, rgb <0.9, 0.6, 0.3> metallic 0.5 } } }
