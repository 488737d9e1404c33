#version 3.7;
// light_spot: spotlights on a floor: POV-Ray's defaults (radius 30, falloff 45, tightness 0), a
// narrow one with tightness, and one pointed through its own transform (the cone and the
// soft edge between radius and falloff).
global_settings { assumed_gamma 1.0 }
camera { location <0, 8, -7> look_at <0, 0, 0.5> }
light_source { <-3, 5, 0> color rgb <1, 0.8, 0.6> spotlight point_at <-3, 0, 0> }
light_source { <3, 6, 2> color rgb <0.6, 0.8, 1> spotlight radius 8 falloff 20 tightness 10 point_at <2, 0, 1> }
light_source { <0, 4, 0> color rgb <0.5, 1, 0.5> spotlight radius 10 falloff 15 point_at <0, 0, 3>
  rotate 20*y translate <0, 0, -1> }
light_source { <0, 10, -10> color rgb 0.15 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-3, 0.6, 0>, 0.6 pigment { color rgb <1, 1, 1> } finish { phong 0.5 } }
