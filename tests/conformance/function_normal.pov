#version 3.7;
// function_normal: a user-defined function as a normal's pattern (its slope tilts the normal),
// with a transform, and a function pattern in a pigment_map.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5> look_at <0, 0.6, 0> }
light_source { <-4, 8, -7> color rgb 1 }
#declare Waves = function { sin(x * 6) * 0.5 + 0.5 + cos(z * 5) * 0.25 };
sphere { <-1.2, 1, 0>, 1
  pigment { color rgb <0.9, 0.8, 0.6> }
  normal { function { Waves(x, y, z) } 0.6 scale 0.8 }
  finish { phong 0.6 }
}
box { <0.3, 0, -0.8>, <2.4, 1.8, 1>
  pigment { function { abs(x - 1.3) + abs(y - 0.9) }
    pigment_map { [0 color rgb <0.9, 0.3, 0.2>] [0.6 checker color rgb 1 color rgb <0.2, 0.3, 0.8> scale 0.25] } }
  normal { function { mod(abs(x) * 3, 1) } 0.4 }
}
plane { y, 0 pigment { color rgb 0.6 } normal { function { Waves(x, 0, z) } 0.5 rotate y * 30 } }
