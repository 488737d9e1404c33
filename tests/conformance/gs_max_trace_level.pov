#version 3.7;
// gs_max_trace_level: two facing mirrors with a ball between them; max_trace_level 3 allows only
// two bounces, so the corridor of reflections stops early.
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0.9, 0.4, -3> look_at <-1.5, 0, 1.2> }
light_source { <0, 4, -1> color rgb <1, 1, 1> }
sphere { <0.6, -0.6, 2.5>, 0.4 pigment { color rgb <0.2, 0.8, 0.3> } }
background { color rgb <0.1, 0.1, 0.2> }
plane { y, -1 pigment { color rgb <0.6, 0.5, 0.4> } }
box { <-1.7, -1, -4>, <-1.5, 1.5, 4> pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 0.9 } }
box { <1.5, -1, -4>, <1.7, 1.5, 4> pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 0.9 } }
sphere { <-0.4, -0.3, 1.2>, 0.5 pigment { color rgb <0.9, 0.2, 0.2> } }
