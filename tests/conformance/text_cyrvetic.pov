#version 3.7;
// povc-test: width=240 height=180
// text with cyrvetic (found without its .ttf, as POV-Ray finds it), an offset in x and y between
// the characters, a thin and a thick text.
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 0.8, -3> look_at <1.5, 0.4, 0> }
light_source { <-2, 5, -6> color rgb 1 }
light_source { <5, 1, -3> color rgb 0.3 }
text { ttf "cyrvetic" "Tegro 0!" 0.2, <0.05, 0.04, 0> pigment { color rgb <0.3, 0.6, 1> } finish { specular 0.5 } translate <0, 0.3, 0> }
text { ttf "cyrvetic.ttf" "kerning" 1, 0 pigment { color rgb <0.9, 0.9, 0.3> } rotate <0, 25, 0> translate <0.2, -0.6, 1> }
