#version 3.7;
// pigment_pattern: a pigment's grey value as a pattern, in a pigment and in a normal, and a
// pattern function under the scene's noise_generator 1 (set before the function is declared).
global_settings { assumed_gamma 1.0 noise_generator 1 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-4, 8, -7> color rgb 1 }
#declare Spots = function { pattern { bozo scale 0.4 } };
plane { y, 0
  pigment { pigment_pattern { agate color_map { [0.4 rgb 0] [0.6 rgb <1, 0.5, 0.2>] } scale 0.8 }
    color_map { [0 rgb <0.1, 0.2, 0.5>] [1 rgb <1, 0.9, 0.7>] } }
}
sphere { <-1.1, 1, 0>, 0.9
  pigment { function { Spots(x, y, z) } color_map { [0 rgb <0.9, 0.1, 0.1>] [1 rgb <1, 1, 0.3>] } }
}
sphere { <1.1, 1, 0>, 0.9
  pigment { color rgb <0.8, 0.8, 0.9> }
  normal { pigment_pattern { checker color rgb 0 color rgb 1 scale 0.3 } 0.6 }
  finish { phong 0.5 }
}
