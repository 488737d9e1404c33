#version 3.7;
// obj_cone: closed cones: a frustum, a pointed cone, an upside-down frustum (cap wider than base).
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> }
light_source { <-4, 7, -5> color rgb <1, 1, 1> }
cone { <0, -1, 0>, 1, <0, 1, 0>, 0.4 pigment { color rgb <0.9, 0.5, 0.2> } }
cone { <-2.3, -1, 0>, 0.7, <-2.3, 1.2, 0>, 0 pigment { color rgb <0.3, 0.8, 0.3> } }
cone { <2.3, -1, 0>, 0.2, <2.3, 1, 0>, 0.8 pigment { color rgb <0.3, 0.5, 0.9> } }
