#version 3.7;
// obj_box: boxes seen from a corner so that three faces of each show; corners given unsorted.
global_settings { assumed_gamma 1.0 }
camera { location <3, 2.5, -4> look_at <0, 0, 0> }
light_source { <-3, 6, -5> color rgb <1, 1, 1> }
box { <1, 1, 1>, <-1, -0.5, -1> pigment { color rgb <0.8, 0.3, 0.2> } }
box { <-2.5, -0.5, 0.5>, <-1.5, 2, 1.5> pigment { color rgb <0.3, 0.6, 0.9> } }
box { <0.6, 1, -1.4>, <1.4, 1.4, -0.6> pigment { color rgb <0.9, 0.9, 0.3> } }
