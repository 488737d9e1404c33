#version 3.7;
// objects.pov: every kind of object: sphere, box, cylinder (closed and open), cone (closed and
// open), plane, quadric, triangle and smooth_triangle, and object { NAME } reuse.
// Meant for 512x512.
global_settings { assumed_gamma 1.0 }

camera { location <0, 4.2, -8.5> look_at <0, 0.8, 0> right x up y angle 50 }
light_source { <-5, 9, -6> color rgb <1, 1, 1> }
light_source { <6, 5, -5> color rgb <0.3, 0.3, 0.35> }
background { color rgb <0.08, 0.08, 0.12> }

#declare Shine = finish { phong 0.6 phong_size 40 }
// back row
sphere { <-2.8, 0.8, 1.5>, 0.8 pigment { color rgb <0.9, 0.3, 0.25> } finish { Shine } }
box { <-0.7, 0, 0.8>, <0.7, 1.4, 2.2> rotate y*25 pigment { color rgb <0.95, 0.75, 0.25> } finish { Shine } }
cylinder { <2.8, 0, 1.5>, <2.8, 1.6, 1.5>, 0.7 pigment { color rgb <0.3, 0.7, 0.4> } finish { Shine } }
// middle row
cylinder { <-2.8, 0, -0.6>, <-2.8, 1.2, -0.6>, 0.6 open pigment { color rgb <0.3, 0.55, 0.9> } finish { Shine } }
cone { <0, 0, -0.6>, 0.7, <0, 1.6, -0.6>, 0 pigment { color rgb <0.8, 0.4, 0.8> } finish { Shine } }
cone { <2.8, 0, -0.6>, 0.25, <2.8, 1.1, -0.6>, 0.7 open pigment { color rgb <0.95, 0.55, 0.2> } finish { Shine } }
// front row
triangle { <-3.6, 0, -2.6>, <-2, 0, -2.6>, <-2.8, 1.3, -2.2> pigment { color rgb <0.85, 0.85, 0.3> } }
#declare C = <0, 0.65, -2.5>;
#declare Gem = texture { pigment { color rgb <0.3, 0.85, 0.85> } finish { phong 0.8 phong_size 20 } }
smooth_triangle { C + 0.6*x, x, C + 0.6*y, y, C - 0.6*z, -z texture { Gem } }
smooth_triangle { C - 0.6*z, -z, C + 0.6*y, y, C - 0.6*x, -x texture { Gem } }
smooth_triangle { C + 0.6*x, x, C - 0.6*y, -y, C - 0.6*z, -z texture { Gem } }
smooth_triangle { C - 0.6*z, -z, C - 0.6*y, -y, C - 0.6*x, -x texture { Gem } }
smooth_triangle { C + 0.6*x, x, C + 0.6*y, y, C + 0.6*z, z texture { Gem } }
smooth_triangle { C - 0.6*x, -x, C + 0.6*y, y, C + 0.6*z, z texture { Gem } }
// a quadric ellipsoid, reused twice
#declare Egg = quadric { <1, 0.45, 1>, <0, 0, 0>, <0, 0, 0>, -0.16 finish { Shine } }
object { Egg translate <2.4, 0.6, -2.6> pigment { color rgb <0.95, 0.9, 0.8> } }
object { Egg rotate z*90 translate <-1.4, 0.4, -3.4> pigment { color rgb <0.6, 0.45, 0.3> } }

plane { y, 0 pigment { color rgb <0.5, 0.5, 0.55> } finish { reflection 0.1 } }
