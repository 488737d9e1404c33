#version 3.7;
// pat_gradient_map: gradient x with a two-entry color_map, a map with repeated values (a hard
// edge) and an entry past 1, gradient y with frequency and phase, a diagonal gradient with the
// default (black to white) map, and the [v1 v2 C1 C2] entry form.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <0, 0, -20> color rgb <1, 1, 1> }
box { <-2.5, 0.2, 0>, <-0.2, 2, 0.1> pigment { gradient x color_map { [0 color rgb <1, 0, 0>] [1 color rgb <0, 0, 1>] } } finish { ambient 0.3 diffuse 0.7 } }
box { <0.2, 0.2, 0>, <2.5, 2, 0.1> pigment { gradient x color_map { [0.2 rgb <1, 1, 0>] [0.5 rgb <0, 1, 0>] [0.5 rgb <1, 0, 1>] [0.9 rgb <0, 1, 1>] } scale 0.8 } finish { ambient 0.3 diffuse 0.7 } }
box { <-2.5, -2, 0>, <-0.2, -0.2, 0.1> pigment { gradient y frequency 3 phase 0.25 color_map { [0 rgb <0.1, 0.1, 0.1>] [0.6 rgb <1, 0.6, 0.2>] [1 rgb <1, 1, 1>] } } finish { ambient 0.3 diffuse 0.7 } }
box { <0.2, -2, 0>, <2.5, -0.2, 0.1> pigment { gradient <1, 1, 0> color_map { [0.0 0.5 color rgb <0.2, 0.2, 1> color rgb <0.9, 0.9, 0.2>] [0.5 1.0 color rgb <0.9, 0.2, 0.2> color rgb <0.2, 0.9, 0.2>] } } finish { ambient 0.3 diffuse 0.7 } }
