#version 3.7;
// bicubic_patch: a type 1 patch split until flat within 0.01 (at most 3 times), declared and used,
// and a type 0 patch split 4 times in u and 2 in v, scaled unevenly (POV-Ray splits it in world
// space) and turned.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-4, 8, -7> color rgb 1 }
plane { y, -0.5 pigment { checker color rgb 0.8 color rgb 0.4 } }
#declare P = bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 3
  <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
  <0, 0, 1>, <1, 1.5, 1>, <2, 1.5, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 1.5, 2>, <2, -1, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, <3, 0, 3> }
object { P pigment { color rgb <0.9, 0.5, 0.3> } finish { phong 0.5 } translate <-3.2, 0, -1> }
bicubic_patch { type 0 u_steps 4 v_steps 2
  <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
  <0, 0, 1>, <1, 1.5, 1>, <2, 1.5, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 1.5, 2>, <2, -1, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, <3, 0, 3>
  pigment { color rgb <0.3, 0.6, 0.9> } scale <0.6, 1, 0.4> rotate y * 30 translate <0.5, 0, -0.5> }
