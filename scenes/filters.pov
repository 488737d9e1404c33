#version 3.7;
// filters.pov: coloured filters and their coloured shadows. Red, green and blue filtering balls
// cast overlapping coloured shadows on a white floor; a yellow filtering slab and a magenta
// transmitting cylinder tint what is behind them; a clear rgbft ball mixes filter and transmit.
// (The slab and the cylinder stand 0.002 above the floor, so that no face coincides with it.)
// Meant for 512x512.
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 5.5, -7.5> look_at <0, 0.5, 0.3> right x up y angle 50 }
light_source { <-2, 9, -3> color rgb <1, 1, 1> }
light_source { <5, 6, -6> color rgb <0.25, 0.25, 0.25> }
background { color rgb <0.7, 0.75, 0.8> }

#declare Shine = finish { phong 0.7 phong_size 60 }
sphere { <-1.5, 0.8, 0>, 0.8 pigment { color rgbf <1, 0.15, 0.15, 0.9> } finish { Shine } }
sphere { <0, 0.8, 0.9>, 0.8 pigment { color rgbf <0.15, 1, 0.15, 0.9> } finish { Shine } }
sphere { <1.5, 0.8, 0>, 0.8 pigment { color rgbf <0.2, 0.3, 1, 0.9> } finish { Shine } }
box { <-3.6, 0.002, -2.2>, <-1.6, 1.6, -2.05> rotate y*-20 pigment { color rgbf <1, 0.9, 0.1, 0.85> } finish { Shine } }
cylinder { <2.3, 0.002, -1.8>, <2.3, 1.5, -1.8>, 0.45 pigment { color rgbt <1, 0.2, 0.8, 0.7> } finish { Shine } }
sphere { <0, 0.5, -1.6>, 0.5 pigment { color rgbft <1, 1, 1, 0.5, 0.4> } finish { Shine } interior { ior 1.5 } }

plane { y, 0 pigment { color rgb <0.95, 0.95, 0.95> } }
