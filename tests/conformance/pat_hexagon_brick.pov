#version 3.7;
// pat_hexagon_brick: hexagon with three colours on the floor, brick with colours, brick_size and
// mortar on a wall, the default brick and hexagon colours on two boxes.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> }
light_source { <-4, 9, -8> color rgb <1, 1, 1> }
plane { y, -1 pigment { hexagon color rgb <0.9, 0.8, 0.6>, color rgb <0.3, 0.5, 0.3>, color rgb <0.5, 0.2, 0.2> scale 0.5 } }
plane { z, 3 pigment { brick color rgb <0.8, 0.8, 0.75>, color rgb <0.6, 0.25, 0.15> brick_size <1, 0.4, 0.6> mortar 0.08 } }
box { <-1, -1, -1>, <1, 1, 1> pigment { brick scale 0.08 } rotate y*20 translate <-2, 0, 0> }
box { <-1, -1, -1>, <1, 1, 1> pigment { hexagon rotate x*90 scale 0.3 } rotate y*-20 translate <2, 0, 0> }
