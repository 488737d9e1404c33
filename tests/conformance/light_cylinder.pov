#version 3.7;
// light_cylinder: cylinder lights (a parallel beam with a soft edge from radius to falloff):
// the defaults (radius 0.75, falloff 1), and a wider one with tightness, through a ball.
global_settings { assumed_gamma 1.0 }
camera { location <0, 8, -7> look_at <0, 0, 0.5> }
light_source { <-2.5, 6, 0> color rgb <1, 0.8, 0.6> cylinder point_at <-2.5, 0, 0.5> }
light_source { <2, 6, 1> color rgb <0.6, 0.8, 1> cylinder radius 1 falloff 2 tightness 2 point_at <2, 0, 1> }
light_source { <0, 10, -10> color rgb 0.15 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <2, 1, 1>, 0.5 pigment { color rgb 1 } }
