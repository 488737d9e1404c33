#version 3.7;
// fog_ground: ground fog (fog_type 2) with fog_offset and fog_alt, and a transmit floor in the
// fog colour, over a floor and balls at several heights and depths.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb <1, 1, 1> }
background { color rgb <0.2, 0.3, 0.6> }
fog { fog_type 2 distance 3 color rgbt <0.9, 0.9, 0.9, 0.1> fog_offset 0 fog_alt 0.5 }
plane { y, -1 pigment { checker color rgb <0.2, 0.5, 0.2> color rgb <0.8, 0.8, 0.6> } }
sphere { <-1.5, 0, 0>, 1 pigment { color rgb <0.8, 0.2, 0.1> } }
sphere { <1.5, 1.5, 4>, 1 pigment { color rgb <0.1, 0.1, 0.6> } }
sphere { <3, -0.5, 10>, 1 pigment { color rgb <0.8, 0.8, 0.1> } }
