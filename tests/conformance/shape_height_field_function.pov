#version 3.7;
// shape_height_field_function: height fields from a function (smooth) and from a pigment
// function (its grey), each a W x H image of the values.
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1.6, -1.2> look_at <0.5, 0.2, 0.5> }
light_source { <-4, 8, -7> color rgb 1 }
height_field { function 60, 40 { 0.5 + 0.3 * sin(x * 9) * cos(y * 7) + x * 0.2 }
  smooth pigment { color rgb <0.9, 0.7, 0.4> } }
height_field { function 50, 50 { pigment { bozo color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.5>] } scale 0.2 } }
  pigment { color rgb <0.4, 0.6, 0.9> } scale <0.6, 0.4, 0.6> translate <0.9, 0, 0.7> }
