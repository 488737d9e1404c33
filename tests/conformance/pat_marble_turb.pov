#version 3.7;
// pat_marble_turb: marble (its default triangle wave) with turbulence and a map, wood with
// turbulence and its default map, marble without turbulence and its default map, agate.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
box { <-2.8, 0.1, 0>, <-0.1, 2.2, 0.1> pigment { marble turbulence 0.8 color_map { [0 rgb <0.95, 0.95, 0.9>] [0.7 rgb <0.6, 0.6, 0.7>] [1 rgb <0.1, 0.1, 0.2>] } scale 0.7 } finish { ambient 0.3 diffuse 0.7 } }
box { <0.1, 0.1, 0>, <2.8, 2.2, 0.1> pigment { wood turbulence 0.05 scale 0.15 rotate x*80 } finish { ambient 0.3 diffuse 0.7 } }
box { <-2.8, -2.2, 0>, <-0.1, -0.1, 0.1> pigment { marble scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }
box { <0.1, -2.2, 0>, <2.8, -0.1, 0.1> pigment { agate scale 0.6 } finish { ambient 0.3 diffuse 0.7 } }
