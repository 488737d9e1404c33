#version 3.7;
// quadrics.pov: quadric surfaces on a floor that hides their lower parts: an egg and a flying
// saucer (ellipsoids), a paraboloid dome, a hyperboloid of one sheet rising like a cooling tower,
// a double cone (its upper nappe opening out of the picture), and an elliptic cylinder written
// with a cross term, all infinite but the ellipsoids. Meant for 512x512.
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -10> look_at <0, 1.2, 0> right x up y angle 55 }
light_source { <-6, 10, -8> color rgb <1, 0.97, 0.9> }
light_source { <8, 5, -6> color rgb <0.3, 0.35, 0.45> }
background { color rgb <0.55, 0.65, 0.85> }

#declare Shine = finish { phong 0.6 phong_size 30 }
// egg: x^2 + z^2 + 0.5625 (y - 0.8)^2 = 0.36: radii 0.6, 0.8, 0.6, resting on the floor
quadric { <1, 0.5625, 1>, <0, 0, 0>, <0, -0.9, 0>, 0 pigment { color rgb <0.95, 0.85, 0.6> } finish { Shine } translate <-1.2, 0, -2.5> }
// saucer: x^2 / 1.44 + (y - 1.3)^2 / 0.09 + z^2 / 1.44 = 1, hovering
quadric { <0.694444, 11.1111, 0.694444>, <0, 0, 0>, <0, -28.8889, 0>, 17.7778 pigment { color rgb <0.7, 0.75, 0.8> } finish { phong 0.9 phong_size 60 reflection 0.3 } translate <1.3, 0, -4.2> }
// dome: y = 1.5 - (x^2 + z^2) / 1.5
quadric { <1, 0, 1>, <0, 0, 0>, <0, 1.5, 0>, -2.25 pigment { color rgb <0.3, 0.7, 0.4> } finish { Shine } translate <-3.6, 0, 1.5> }
// cooling tower: x^2 - (y - 2.2)^2 / 4 + z^2 = 0.5
quadric { <1, -0.25, 1>, <0, 0, 0>, <0, 1.1, 0>, -1.71 pigment { color rgb <0.85, 0.8, 0.75> } finish { Shine } translate <0.2, 0, 4> }
// double cone: x^2 + z^2 = (y - 1.2)^2 / 16, apex at y = 1.2
quadric { <1, -0.0625, 1>, <0, 0, 0>, <0, 0.15, 0>, -0.09 pigment { color rgb <0.9, 0.35, 0.25> } finish { Shine } translate <3.6, 0, 3> }
// slanted elliptic cylinder along <1,1,0>: (x - y)^2 / 2 + z^2 = 0.09
quadric { <0.5, 0.5, 1>, <-1, 0, 0>, <0, 0, 0>, -0.09 pigment { color rgb <0.35, 0.45, 0.9> } finish { Shine } translate <-5.3, 0, 4> }
// a real sphere for comparison with the quadric egg
sphere { <0.25, 0.35, -3.6>, 0.35 pigment { color rgb <0.95, 0.75, 0.2> } finish { Shine } }

plane { y, 0 pigment { color rgb <0.55, 0.5, 0.45> } finish { diffuse 0.7 reflection 0.1 } }
