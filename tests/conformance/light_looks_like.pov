#version 3.7;
// light_looks_like: the object stands where the light is (moved by the transforms after it, as in POV-Ray) and casts no shadow.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> }
light_source { <10, 10, -10> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
light_source { <-2, 1, 0> color rgb 0.5 looks_like { sphere { 0, 0.3 pigment { color rgb <1,0,0> } finish { ambient 1 } } } translate <0, 1, 0> }
light_source { <2, 1, 0> color rgb 0.5 translate <0, 0.5, 0> looks_like { box { -0.3, 0.3 pigment { color rgb <0,1,0> } } } rotate <0,0,20> }
