#version 3.7;
// fin_phong: phong highlights: phong 1 with phong_size 3 and 15, phong 0.4 with the default
// phong_size 40; two lights give two highlights on each ball.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4.5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
light_source { <4, -1, -4> color rgb <0.5, 0.5, 0.6> }
sphere { <-1.8, 0, 0>, 0.85 pigment { color rgb <0.6, 0.1, 0.1> } finish { phong 1 phong_size 3 } }
sphere { <0, 0, 0>, 0.85 pigment { color rgb <0.6, 0.1, 0.1> } finish { phong 1 phong_size 15 } }
sphere { <1.8, 0, 0>, 0.85 pigment { color rgb <0.6, 0.1, 0.1> } finish { phong 0.4 } }
