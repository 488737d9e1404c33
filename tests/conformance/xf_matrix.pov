#version 3.7;
// xf_matrix: matrix <m00..m32>: a box sheared along x by y (x' = x + 0.6 y) and moved by the
// matrix's last row; a sheared sphere with a highlight; a mirror image made with scale <-1,1,1>.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0, 0> }
light_source { <-3, 6, -6> color rgb <1, 1, 1> }
box { <-0.5, -1, -0.5>, <0.5, 1, 0.5> matrix < 1, 0, 0,  0.6, 1, 0,  0, 0, 1,  -2, 0, 0 >
  pigment { color rgb <0.9, 0.4, 0.2> } }
sphere { <0, 0, 0>, 0.8 matrix < 1, 0.5, 0,  0, 1, 0,  0.4, 0, 1,  0.2, 0.3, 0 >
  pigment { color rgb <0.3, 0.8, 0.3> } finish { phong 0.8 phong_size 10 } }
triangle { <0.3, -1, 0>, <1.3, -1, 0>, <1.3, 1, -0.5> scale <-1, 1, 1> translate <3.6, 0, 0>
  pigment { color rgb <0.3, 0.5, 0.9> } }
