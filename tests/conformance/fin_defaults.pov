#version 3.7;
// fin_defaults: finish {} is exactly the default finish: the left ball has no finish, the middle
// one finish {}, the right one all the defaults written out; all three must look the same.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4.5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
sphere { <-1.8, 0, 0>, 0.85 pigment { color rgb <0.7, 0.5, 0.9> } }
sphere { <0, 0, 0>, 0.85 pigment { color rgb <0.7, 0.5, 0.9> } finish { } }
sphere { <1.8, 0, 0>, 0.85 pigment { color rgb <0.7, 0.5, 0.9> }
  finish { ambient 0.1 diffuse 0.6 phong 0 phong_size 40 specular 0 roughness 0.05 brilliance 1
           metallic 0 reflection 0 } }
