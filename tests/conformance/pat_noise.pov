#version 3.7;
// pat_noise: the noise patterns: bozo (default map), spotted and bumps with maps, granite,
// dents, wrinkles; and checker with turbulence (the point displaced).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
box { <-2.8, 0.8, 0>, <-1, 2.2, 0.1> pigment { bozo scale 0.4 } finish { ambient 0.3 diffuse 0.7 } }
box { <-0.9, 0.8, 0>, <0.9, 2.2, 0.1> pigment { spotted color_map { [0 rgb <1, 1, 1>] [1 rgb <0.1, 0.3, 0.1>] } scale 0.3 } finish { ambient 0.3 diffuse 0.7 } }
box { <1, 0.8, 0>, <2.8, 2.2, 0.1> pigment { bumps color_map { [0 rgb <0.2, 0.1, 0>] [1 rgb <1, 0.8, 0.4>] } scale 0.2 } finish { ambient 0.3 diffuse 0.7 } }
box { <-2.8, -0.7, 0>, <-1, 0.7, 0.1> pigment { granite color_map { [0 rgb <0.9, 0.8, 0.8>] [0.4 rgb <0.5, 0.3, 0.3>] [1 rgb <0.1, 0.05, 0.05>] } scale 1.5 } finish { ambient 0.3 diffuse 0.7 } }
box { <-0.9, -0.7, 0>, <0.9, 0.7, 0.1> pigment { dents color_map { [0 rgb <0, 0, 0.2>] [0.3 rgb <1, 1, 1>] } scale 0.3 } finish { ambient 0.3 diffuse 0.7 } }
box { <1, -0.7, 0>, <2.8, 0.7, 0.1> pigment { wrinkles color_map { [0 rgb <0.3, 0, 0>] [1 rgb <1, 1, 0.7>] } scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }
box { <-2.8, -2.2, 0>, <2.8, -0.8, 0.1> pigment { checker color rgb <1, 1, 1> color rgb <0.1, 0.4, 0.9> turbulence 0.3 octaves 3 omega 0.6 lambda 2.5 scale 0.4 } finish { ambient 0.3 diffuse 0.7 } }
