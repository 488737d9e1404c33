// The shapes beyond the assignment's: a torus, a lathe vase, a sor goblet, a prism star, a blob,
// a text and a superellipsoid, on a bumpy floor.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 1, 0> angle 50 }
light_source { <-6, 10, -8> color rgb <1, 0.97, 0.9> }
light_source { <6, 5, -6> color rgb 0.35 shadowless }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.85, 0.8>] [0.5 rgb <0.3, 0.45, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.55 scale 1.5 } normal { bumps 0.08 scale 0.5 } finish { reflection 0.05 } }

torus { 0.8, 0.25 sturm rotate <-60, 0, 20> translate <-3.2, 1.1, 1> pigment { color rgb <1, 0.55, 0.1> } finish { phong 0.7 } }
lathe { cubic_spline 8, <0, -0.2>, <0.5, 0>, <0.8, 0.5>, <0.4, 1.2>, <0.35, 1.6>, <0.6, 2.1>, <0.55, 2.2>, <0, 2.4>
  translate <-1.4, 0, 1.2> pigment { color rgb <0.2, 0.5, 0.9> } finish { phong 0.8 reflection 0.1 } }
sor { 7, <0, -0.1>, <0.5, 0>, <0.1, 0.3>, <0.08, 1>, <0.6, 1.4>, <0.7, 1.9>, <0.6, 2.1>
  translate <0.4, 0, 1.6> pigment { color rgbf <0.9, 1, 0.9, 0.8> } interior { ior 1.5 } finish { phong 0.9 } }
prism { linear_spline 0, 0.4, 11, <0, 1>, <0.25, 0.35>, <0.95, 0.3>, <0.4, -0.1>, <0.6, -0.8>, <0, -0.4>,
  <-0.6, -0.8>, <-0.4, -0.1>, <-0.95, 0.3>, <-0.25, 0.35>, <0, 1>
  rotate <-90, 0, 0> translate <2.3, 1, 1.4> pigment { color rgb <1, 0.85, 0.2> } finish { phong 0.5 } }
blob { threshold 0.6 sphere { <-0.5, 0, 0>, 0.8, 1 } sphere { <0.5, 0, 0>, 0.8, 1 } sphere { <0, 0.6, 0>, 0.7, 1 }
  translate <3.6, 0.5, 2.8> pigment { color rgb <0.3, 0.85, 0.4> } finish { phong 0.6 } }
text { ttf "timrom.ttf" "povc" 0.25, 0 scale 1.1 translate <-1.3, 0, -1.6> pigment { color rgb <0.8, 0.15, 0.15> } finish { phong 0.4 } }
superellipsoid { <0.3, 0.3> scale 0.45 translate <-3.4, 0.45, -1> pigment { color rgb <0.7, 0.3, 0.8> } finish { phong 0.6 } }
