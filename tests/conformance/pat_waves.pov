#version 3.7;
// pat_waves: the wave types on gradient x (ramp, triangle, sine, scallop, cubic, poly 3),
// each a band of the picture, with frequency 2.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <0, 0, -20> color rgb <1, 1, 1> }
box { <-2.6, 1.3, 0>, <2.6, 2, 0.1> pigment { gradient x frequency 2 color_map { [0 rgb <0.05, 0.1, 0.4>] [1 rgb <1, 0.9, 0.3>] } } finish { ambient 0.4 diffuse 0.6 } }
box { <-2.6, 0.5, 0>, <2.6, 1.2, 0.1> pigment { gradient x triangle_wave frequency 2 color_map { [0 rgb <0.05, 0.1, 0.4>] [1 rgb <1, 0.9, 0.3>] } } finish { ambient 0.4 diffuse 0.6 } }
box { <-2.6, -0.3, 0>, <2.6, 0.4, 0.1> pigment { gradient x sine_wave frequency 2 color_map { [0 rgb <0.05, 0.1, 0.4>] [1 rgb <1, 0.9, 0.3>] } } finish { ambient 0.4 diffuse 0.6 } }
box { <-2.6, -1.1, 0>, <2.6, -0.4, 0.1> pigment { gradient x scallop_wave frequency 2 color_map { [0 rgb <0.05, 0.1, 0.4>] [1 rgb <1, 0.9, 0.3>] } } finish { ambient 0.4 diffuse 0.6 } }
box { <-2.6, -1.9, 0>, <-0.05, -1.2, 0.1> pigment { gradient x cubic_wave frequency 2 color_map { [0 rgb <0.05, 0.1, 0.4>] [1 rgb <1, 0.9, 0.3>] } } finish { ambient 0.4 diffuse 0.6 } }
box { <0.05, -1.9, 0>, <2.6, -1.2, 0.1> pigment { gradient x poly_wave 3 frequency 2 color_map { [0 rgb <0.05, 0.1, 0.4>] [1 rgb <1, 0.9, 0.3>] } } finish { ambient 0.4 diffuse 0.6 } }
