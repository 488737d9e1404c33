#version 3.7;
// pat_cells: the cells pattern, one random value per unit cube from POV-Ray's table: the
// default grey map, a colour map over cubes on both sides of zero, and with turbulence.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare F = finish { ambient 0.3 diffuse 0.7 }
box { <-2.8, 0.1, -0.3>, <-0.05, 2.2, 0.1> pigment { cells scale 0.3 } finish { F } }
box { <0.05, 0.1, -0.3>, <2.8, 2.2, 0.1> pigment { cells color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale <0.4, 0.25, 0.7> } finish { F } }
box { <-2.8, -2.2, -0.3>, <2.8, -0.1, 0.1> pigment { cells turbulence 0.4 color_map { [0 rgb <0.1, 0.1, 0.1>] [1 rgb <1, 0.9, 0.5>] } scale 0.5 rotate <0, 30, 20> } finish { F } }
