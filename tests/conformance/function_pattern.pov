#version 3.7;
// function_pattern: user-defined functions as patterns. A float function past 0..1 (POV-Ray
// wraps it), one calling another with its own parameters, select and the float functions, a
// pattern function and a pigment function's channel inside a function; a declared float kept.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-4, 8, -7> color rgb 1 }
#declare K = 0.75;
#declare Ripple = function(a, b) { sin(a * 4) * cos(b * 3) * 0.5 + 0.5 };
#declare Wrap = function { x * K + abs(z) };
#declare Rings = function { pattern { onion scale 0.3 } };
#declare Tint = function { pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [1 rgb <0, 0.4, 1>] } scale 2 } };
plane { y, 0
  pigment { function { Wrap(x, y, z) }
    color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.9, 0.8, 0.3>] [1 rgb <0.9, 0.2, 0.1>] } }
}
box { <-2.6, 0, -1>, <-0.8, 1.6, 0.6>
  pigment { function { Ripple(x, y) } color_map { [0 rgb 0.1] [1 rgb <0.2, 0.9, 0.4>] } }
}
sphere { <0.6, 0.9, -0.4>, 0.85
  pigment { function { select(y - 0.9, Rings(x, y, z), max(0.2, min(x, 0.8)), 1 - Rings(x, y, z)) }
    color_map { [0 rgb <1, 1, 0.9>] [1 rgb <0.5, 0, 0.3>] } }
}
sphere { <2.2, 0.7, 0.4>, 0.7
  pigment { function { Tint(x, y, z).red * 0.7 + Tint(x, y, z).gray * 0.3 }
    color_map { [0 rgb <0, 0, 0.5>] [1 rgb <1, 1, 0.4>] } }
}
