#version 3.7;
// isosurface: a function's zero set in a box and in a sphere container, with a threshold,
// max_gradient, the container's surface where the function is below it (the cut box), `open`,
// a transform, functions.inc's f_sphere and f_rounded_box, and a function calling another.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.4, 0> }
light_source { <-4, 8, -7> color rgb 1 }
#declare f_sphere = function { internal(61) };
#declare f_rounded_box = function { internal(60) };
#declare Wavy = function { f_sphere(x, y, z, 0.9) + sin(x * 8) * 0.05 };
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.4 } }
isosurface { function { Wavy(x, y, z) } contained_by { box { -1, 1 } } max_gradient 1.5
  pigment { color rgb <0.9, 0.5, 0.3> } finish { phong 0.5 } translate <-2, 0, 0.5> }
isosurface { function { y + sin(x * 3) * 0.3 * cos(z * 2) } contained_by { sphere { 0, 1 } }
  max_gradient 2 pigment { color rgb <0.3, 0.6, 0.9> } rotate y * 30 }
isosurface { function { x * x + z * z - 0.4 } threshold 0.1 contained_by { box { <-1, -0.8, -1>, <1, 0.8, 1> } }
  max_gradient 2 open pigment { color rgb <0.5, 0.9, 0.4> } scale 0.8 translate <2, 0, 0.6> }
isosurface { function { f_rounded_box(x, y, z, 0.2, 0.6, 0.4, 0.6) } contained_by { box { <-1, -1, -1>, <1, 1, 0> } }
  max_gradient 1.1 pigment { color rgb <0.9, 0.9, 0.5> } translate <0.2, -0.5, -2> }
