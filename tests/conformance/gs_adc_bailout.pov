#version 3.7;
// gs_adc_bailout: the same facing mirrors, reflection 0.5, max_trace_level 20, and
// adc_bailout 0.2: a ray of weight 0.5 * 0.5 * 0.5 < 0.2 is not traced.
global_settings { assumed_gamma 1.0 max_trace_level 20 adc_bailout 0.2 }
camera { location <0.9, 0.4, -3> look_at <-1.5, 0, 1.2> }
light_source { <0, 4, -1> color rgb <1, 1, 1> }
sphere { <0.6, -0.6, 2.5>, 0.4 pigment { color rgb <0.2, 0.8, 0.3> } }
background { color rgb <0.1, 0.1, 0.2> }
plane { y, -1 pigment { color rgb <0.6, 0.5, 0.4> } }
box { <-1.7, -1, -4>, <-1.5, 1.5, 4> pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 0.5 } }
box { <1.5, -1, -4>, <1.7, 1.5, 4> pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 0.5 } }
sphere { <-0.4, -0.3, 1.2>, 0.5 pigment { color rgb <0.9, 0.2, 0.2> } }
