#version 3.7;
// pat_noise_generator: global_settings { noise_generator 1 } for the noise patterns that do not
// choose (bozo, wrinkles, granite), and a pattern's own noise_generator 3 (Perlin) and 2.
global_settings { assumed_gamma 1.0 noise_generator 1 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
box { <-2.8, 0.1, 0>, <-0.1, 2.2, 0.1> pigment { bozo color_map { [0 rgb <1, 1, 1>] [1 rgb <0.1, 0.2, 0.6>] } scale 0.4 } finish { ambient 0.3 diffuse 0.7 } }
box { <0.1, 0.1, 0>, <2.8, 2.2, 0.1> pigment { wrinkles color_map { [0 rgb <0.3, 0, 0>] [1 rgb <1, 1, 0.7>] } scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }
box { <-2.8, -2.2, 0>, <-0.1, -0.1, 0.1> pigment { granite color_map { [0 rgb <0.9, 0.8, 0.8>] [1 rgb <0.1, 0.05, 0.05>] } scale 1.5 } finish { ambient 0.3 diffuse 0.7 } }
box { <0.1, -2.2, 0>, <1.4, -0.1, 0.1> pigment { bozo noise_generator 3 color_map { [0 rgb <1, 1, 1>] [1 rgb <0, 0.4, 0>] } scale 0.3 } finish { ambient 0.3 diffuse 0.7 } }
box { <1.5, -2.2, 0>, <2.8, -0.1, 0.1> pigment { bozo noise_generator 2 color_map { [0 rgb <1, 1, 1>] [1 rgb <0.4, 0, 0.4>] } scale 0.3 } finish { ambient 0.3 diffuse 0.7 } }
