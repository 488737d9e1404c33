#version 3.7;
// pat_average: the average pattern: a pigment_map's pigments averaged with their weights (a
// weight left out is 1), transformed as a whole, with transparent entries, and an average
// inside another pattern's pigment_map.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -6> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
background { rgb <0.2, 0.2, 0.3> }
#declare Mix = pigment { average pigment_map { [1 gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }] [3 checker rgb <1, 1, 1> rgb <0, 0.3, 0> scale 0.5] } };
plane { z, 1.5 pigment { average pigment_map { [2 Mix] [gradient y color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0, 0>] } scale 3 translate -1.5*y] [0.5 rgb <0, 1, 1>] } scale 2 rotate z*20 } }
sphere { <-2, 0, 0>, 1 pigment { average pigment_map { [1 rgbt <1, 0.2, 0.2, 0.8>] [1 bozo color_map { [0 rgbf <1, 1, 1, 0.5>] [1 rgb <0.1, 0.1, 0.6>] } scale 0.3] } } }
sphere { <0.3, 0, 0>, 1 pigment { gradient y pigment_map { [0 rgb <0.9, 0.9, 0.9>] [1 average pigment_map { [1 rgb <1, 0, 0>] [2 onion color_map { [0 rgb 0] [1 rgb <0, 1, 0>] } scale 0.3] }] } translate -0.5*y } }
box { <1.6, -1, -0.5>, <3.2, 1, 0.5> pigment { Mix scale 0.5 } }
