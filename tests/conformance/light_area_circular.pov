#version 3.7;
// light_area_circular: a circular area light and an oriented one (its axes turned to face each
// point), both without jitter, and a spotlight that is also an area light.
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -8> look_at <0, 0.5, 0> }
light_source { <-2, 6, -2> color rgb <0.8, 0.6, 0.4> area_light <3, 0, 0>, <0, 0, 3>, 6, 6 circular adaptive 2 }
light_source { <4, 3, -2> color rgb <0.4, 0.6, 0.8> area_light <2, 0, 0>, <0, 2, 0>, 5, 5 circular orient }
light_source { <0, 7, 3> color rgb 0.5 spotlight radius 20 falloff 30 point_at <0, 0, 0>
  area_light <1, 0, 0>, <0, 0, 1>, 3, 3 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-0.5, 1, 0>, 1 pigment { color rgb 1 } }
cylinder { <1.8, 0, 0.5>, <1.8, 2, 0.5>, 0.3 pigment { color rgb <1, 0.9, 0.8> } }
