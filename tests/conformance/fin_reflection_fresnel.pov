#version 3.7;
// fin_reflection_fresnel: reflection { C fresnel } with the interior's ior: a glass ball (ior
// 1.5, refraction as well), an opaque ball (ior 2.5) whose reflection goes from dark straight on
// to full at the rim, a ball with a range and fresnel, and one with conserve_energy.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.3, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
plane { y, -1 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.6> } }
plane { z, 4 pigment { gradient x color_map { [0 rgb <0.9, 0.5, 0.1>] [1 rgb <0.1, 0.7, 0.3>] } } }
sphere { <-2.1, 0, 0>, 0.9 pigment { color rgbf <1, 1, 1, 0.9> }
         finish { ambient 0 diffuse 0.1 reflection { 1 fresnel on } } interior { ior 1.5 } }
sphere { <0, 0, 0>, 0.9 pigment { color rgb 0.05 }
         finish { reflection { 1.0 fresnel } } interior { ior 2.5 } }
sphere { <2.1, 0, 0>, 0.9 pigment { color rgb <0.2, 0.5, 0.2> }
         finish { reflection { 0.1, 0.9 fresnel on } } interior { ior 1.3 } }
sphere { <0, -0.55, -1.8>, 0.45 pigment { color rgbt <0.8, 0.8, 1, 0.7> }
         finish { reflection { 0.2, 1 fresnel } conserve_energy } interior { ior 1.6 } }
