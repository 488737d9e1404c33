#version 3.7;
// pat_shadow_filter: a transparent checker pane (filter and transmit cells) casts a patterned
// shadow: the shadow ray takes the pigment where it crosses the pane.
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> }
light_source { <0, 6, -1> color rgb <1, 1, 1> }
plane { y, -1 pigment { color rgb <0.9, 0.9, 0.9> } }
box { <-1.5, 1, -1.5>, <1.5, 1.05, 1.5> pigment { checker color rgbf <1, 0.2, 0.2, 0.9> color rgbt <0.2, 0.2, 1, 0.6> scale 0.5 } }
