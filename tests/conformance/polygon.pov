#version 3.7;
// polygon: two sub-polygons (a square with a hole) of 2-D points, and an unclosed star of
// 3-D points in a tilted plane (closed as POV-Ray closes it), each moved.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-4, 8, -7> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.4 } }
// A square with a square hole (two sub-polygons), standing, rotated.
polygon { 10, <0,0>, <2,0>, <2,2>, <0,2>, <0,0>, <0.5,0.5>, <1.5,0.5>, <1.5,1.5>, <0.5,1.5>, <0.5,0.5>
  pigment { color rgb <0.9, 0.4, 0.2> } translate <-2.2, 0.1, 0> rotate y * 20 }
// A star, not closed (POV-Ray closes it), in 3-D points on a tilted plane.
polygon { 5, <0, 0, 0>, <1, 0.2, 0.5>, <0.2, 1, 0.1>, <0.8, 1.1, 0.4>, <0.9, -0.1, 0.45>
  pigment { color rgb <0.3, 0.6, 0.9> } translate <0.6, 0.4, -0.5> }
