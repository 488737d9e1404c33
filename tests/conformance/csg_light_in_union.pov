#version 3.7;
// csg_light_in_union: a spotlight among a union's objects moves with the union (its point_at too).
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
plane { y, 0 pigment { rgb 0.8 } }
union {
  light_source { <0, 3, 0> color rgb 1 spotlight point_at <0, 0, 0> radius 15 falloff 25 }
  sphere { <0, 0.5, 1>, 0.5 pigment { rgb <1, 0.3, 0.3> } }
  translate <1, 0, 0>
}
