#version 3.7;
// fin_metallic_phong: phong highlights on gold-coloured balls: plain (white highlight), bare
// metallic (highlight takes the pigment colour), metallic 0.5.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4.5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
light_source { <4, 0, -3> color rgb <0.6, 0.6, 0.6> }
sphere { <-1.8, 0, 0>, 0.85 pigment { color rgb <0.9, 0.6, 0.1> } finish { phong 1 phong_size 6 } }
sphere { <0, 0, 0>, 0.85 pigment { color rgb <0.9, 0.6, 0.1> } finish { phong 1 phong_size 6 metallic } }
sphere { <1.8, 0, 0>, 0.85 pigment { color rgb <0.9, 0.6, 0.1> } finish { phong 1 phong_size 6 metallic 0.5 } }
