#version 3.7;
// xf_order: transforms apply in the order written: translate-then-rotate (orbits the origin, red)
// versus rotate-then-translate (blue); scale-then-translate (green) versus
// translate-then-scale (yellow, its offset doubled too).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <-3, 5, -8> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 0.15 pigment { color rgb 1 } }
box { <-0.6, -0.25, -0.25>, <0.6, 0.25, 0.25> translate <2, 0, 0> rotate z*60 pigment { color rgb <0.9, 0.3, 0.2> } }
box { <-0.6, -0.25, -0.25>, <0.6, 0.25, 0.25> rotate z*60 translate <2, 0, 0> pigment { color rgb <0.2, 0.5, 0.9> } }
sphere { <0, 0, 0>, 0.3 scale 2 translate <-2, -0.9, 0> pigment { color rgb <0.3, 0.8, 0.3> } }
sphere { <0, 0, 0>, 0.3 translate <-0.4, -0.6, 0> scale 2 translate <0, 0, 0> pigment { color rgb <0.9, 0.8, 0.2> } }
