#version 3.7;
// pat_fractal_maps: the maps the fractal patterns get without one: mandel (its own colour
// map), mandel with exponent 3, julia and magnet, and mandel's default exterior and interior.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare F = finish { ambient 0.5 diffuse 0.5 }
box { <-2.8, 0.1, -0.3>, <-0.05, 2.2, 0.1> pigment { mandel 60 scale 0.9 translate <-1.0, 1.15, 0> } finish { F } }
box { <0.05, 0.1, -0.3>, <2.8, 2.2, 0.1> pigment { mandel 60 exponent 3 scale 0.9 translate <1.4, 1.15, 0> } finish { F } }
box { <-2.8, -2.2, -0.3>, <-0.05, -0.1, 0.1> pigment { julia <0.353, 0.288>, 60 scale 0.9 translate <-1.4, -1.15, 0> } finish { F } }
box { <0.05, -2.2, -0.3>, <2.8, -0.1, 0.1> pigment { magnet 1 mandel 60 scale 0.6 translate <1, -1.15, 0> } finish { F } }
