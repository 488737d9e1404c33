#version 3.7;
// povc-test: width=240 height=180
// text with crystal.ttf (2048 units to the em), lit from the side so that its walls show.
global_settings { assumed_gamma 1.0 }
camera { location <2, 1.5, -4> look_at <2.2, 0.4, 0> }
light_source { <8, 4, -4> color rgb 1 }
light_source { <-4, 6, -6> color rgb 0.5 }
text { ttf "crystal.ttf" "Crystal 3.7" 0.5, 0 pigment { color rgb <0.6, 1, 0.6> } rotate <0, -20, 0> }
