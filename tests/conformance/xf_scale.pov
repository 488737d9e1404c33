#version 3.7;
// xf_scale: non-uniform scale: a sphere stretched into an ellipsoid (the highlight follows the
// inverse-transpose normals), a uniform scale by a float, and a cylinder squashed along x.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0, 0> }
light_source { <-3, 5, -6> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 scale <1.6, 0.6, 0.8> rotate z*20 translate <-1.2, 0.2, 0>
  pigment { color rgb <0.9, 0.4, 0.2> } finish { phong 0.8 phong_size 12 } }
sphere { <0, 0, 0>, 1 scale 0.5 translate <1.8, 1, 0> pigment { color rgb <0.3, 0.8, 0.3> } finish { phong 0.8 phong_size 12 } }
cylinder { <0, -1, 0>, <0, 0.3, 0>, 0.8 scale <0.4, 1, 1.5> translate <1.8, -0.3, 0>
  pigment { color rgb <0.3, 0.5, 0.9> } finish { phong 0.8 phong_size 12 } }
