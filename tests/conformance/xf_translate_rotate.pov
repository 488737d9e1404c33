#version 3.7;
// xf_translate_rotate: rotate <a,b,c> is x then y then z: the left bar has rotate <0,40,30>,
// the middle one the same as rotate y*40 rotate z*30 (identical), the right one
// rotate z*30 rotate y*40 (different); each then translated.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5.5> look_at <0, 0, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
box { <-1, -0.2, -0.2>, <1, 0.2, 0.2> rotate <0, 40, 30> translate <-2.5, 0, 0> pigment { color rgb <0.9, 0.3, 0.2> } }
box { <-1, -0.2, -0.2>, <1, 0.2, 0.2> rotate y*40 rotate z*30 translate <0, 0, 0> pigment { color rgb <0.9, 0.3, 0.2> } }
box { <-1, -0.2, -0.2>, <1, 0.2, 0.2> rotate z*30 rotate y*40 translate <2.5, 0, 0> pigment { color rgb <0.2, 0.5, 0.9> } }
box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> rotate x*45 translate <0, -1.5, 0> pigment { color rgb <0.3, 0.8, 0.3> } }
