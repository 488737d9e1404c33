#version 3.7;
// pat_crackle: crackle's cells from POV-Ray's random point table: the default form <-1,1,0>
// with a map, form <1,0,0> (the distance to the nearest point), metric 1 with an offset, metric
// 3 (a power), and solid (one noise value per cell); negative coordinates included.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare F = finish { ambient 0.3 diffuse 0.7 }
box { <-2.8, 0.8, -0.3>, <-1, 2.2, 0.1> pigment { crackle color_map { [0 rgb <0.1, 0.05, 0>] [0.05 rgb <0.9, 0.8, 0.6>] [1 rgb <0.6, 0.4, 0.2>] } scale 0.5 } finish { F } }
box { <-0.9, 0.8, -0.3>, <0.9, 2.2, 0.1> pigment { crackle form <1, 0, 0> color_map { [0 rgb <1, 1, 1>] [1 rgb <0, 0.2, 0.6>] } scale 0.4 } finish { F } }
box { <1, 0.8, -0.3>, <2.8, 2.2, 0.1> pigment { crackle metric 1 offset 0.2 form <-1, 1, 0> color_map { [0 rgb <0, 0, 0>] [0.4 rgb <1, 0.6, 0.2>] } scale 0.45 } finish { F } }
box { <-2.8, -0.7, -0.3>, <-0.05, 0.7, 0.1> pigment { crackle metric 3 form <0.3, 0.6, 0> color_map { [0 rgb <0.1, 0.3, 0.1>] [1 rgb <1, 1, 0.6>] } scale 0.5 translate <-3, 1, 0> } finish { F } }
box { <0.05, -0.7, -0.3>, <2.8, 0.7, 0.1> pigment { crackle solid color_map { [0 rgb <0.9, 0.1, 0.1>] [0.5 rgb <0.1, 0.9, 0.1>] [1 rgb <0.1, 0.1, 0.9>] } scale 0.35 } finish { F } }
box { <-2.8, -2.2, -0.3>, <2.8, -0.8, 0.1> pigment { crackle turbulence 0.3 color_map { [0 rgb <0, 0, 0>] [0.1 rgb <1, 1, 1>] } scale 0.3 } finish { F } }
