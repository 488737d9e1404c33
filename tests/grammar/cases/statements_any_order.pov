sphere { 0, 1 }
camera { location -5*z }
#declare R = 1;
light_source { <1, 1, 1> }
background { rgb 0 }
global_settings { max_trace_level 3 }
#version 3.7;
plane { y, -R }
