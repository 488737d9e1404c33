#version 3.7;
// povc-test: width=240 height=180
// text in CSG: letters cut by a box (their insides show the cut), a text intersected with a
// sphere, a slab with text carved out of it, and a glass text; internal 1 is timrom.ttf.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.2, 0> }
light_source { <-3, 6, -6> color rgb 1 }
light_source { <5, 3, -5> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.3 } }
difference { text { internal 1 "CUT" 1, 0 } box { <-1, 0.35, -1>, <3, 2, 0.5> } pigment { color rgb <1, 0.4, 0.3> } scale 1.2 rotate <0, -30, 0> translate <-2.2, -0.2, 0> }
intersection { text { ttf "cyrvetic.ttf" "O" 1, 0 scale 2 translate <-0.7, -0.7, -0.5> } sphere { 0, 0.8 } pigment { color rgb <0.3, 0.9, 0.4> } translate <0.4, 0.2, 0> }
difference { box { <0, -0.6, 0>, <2.2, 0.6, 0.4> } text { ttf "timrom.ttf" "Ab" 0.6, 0 scale 1.2 translate <0.2, -0.35, -0.1> } pigment { color rgb <0.5, 0.6, 1> } rotate <0, 20, 0> translate <1.2, 0, 0.5> }
text { ttf "crystal.ttf" "glass" 0.3, 0 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } scale 0.6 translate <-1, 0.9, -1> }
