#version 3.7;
// pat_spiral: spiral1 and spiral2 about the z axis (their default triangle wave), with 1, 3 and
// 5 arms, a negative arm count, a sine wave, and spiral1 with turbulence (displaced and added).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare F = finish { ambient 0.3 diffuse 0.7 }
#declare M = color_map { [0 rgb <0.1, 0.1, 0.4>] [0.5 rgb <1, 0.9, 0.3>] [1 rgb <0.6, 0.1, 0.1>] }
box { <-2.8, 0.1, -0.3>, <-1, 2.2, 0.1> pigment { spiral1 1 color_map { M } scale 0.5 translate <-1.9, 1.15, 0> } finish { F } }
box { <-0.9, 0.1, -0.3>, <0.9, 2.2, 0.1> pigment { spiral1 5 color_map { M } scale 0.8 translate <0, 1.15, 0> } finish { F } }
box { <1, 0.1, -0.3>, <2.8, 2.2, 0.1> pigment { spiral1 -3 sine_wave color_map { M } translate <1.9, 1.15, 0> } finish { F } }
box { <-2.8, -2.2, -0.3>, <-1, -0.1, 0.1> pigment { spiral2 3 color_map { M } scale 0.5 translate <-1.9, -1.15, 0> } finish { F } }
box { <-0.9, -2.2, -0.3>, <0.9, -0.1, 0.1> pigment { spiral2 8 color_map { M } translate <0, -1.15, 0> } finish { F } }
box { <1, -2.2, -0.3>, <2.8, -0.1, 0.1> pigment { spiral1 4 turbulence 0.2 color_map { M } scale 0.6 translate <1.9, -1.15, 0> } finish { F } }
