#version 3.7;
// normal_glass_declared: a declared normal used in a texture and modified in an object
// (`normal { N scale ... }`), a bumpy glass ball (the tilted normal bends the refracted rays),
// and #default's normal amount.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4.5> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
#declare Bumpy = normal { bumps 0.6 scale 0.15 }
plane { z, 3 pigment { checker rgb <0.1, 0.3, 0.8>, rgb 0.9 } }
plane { y, 0 texture { pigment { color rgb <0.8, 0.7, 0.6> } normal { Bumpy } } }
sphere { <-0.9, 1, 0>, 0.8
  pigment { color rgbf <1, 1, 1, 0.9> }
  normal { Bumpy scale 2 }
  finish { phong 0.8 }
  interior { ior 1.5 }
}
#default { normal { bump_size 0.9 } }
sphere { <1.2, 0.8, 0.3>, 0.8 pigment { color rgb <0.9, 0.4, 0.4> } normal { dents scale 0.3 } }
