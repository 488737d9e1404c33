#version 3.7;
// normal_crackle: crackle as a normal (its slope sampled around the point): the default form
// on a ball with a highlight, form <1,0,0> with a slope-map-free amount on the floor, and a
// solid crackle (flat cells, creased at their borders) on a wall.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
sphere { <-0.7, 1, 0>, 0.9
  pigment { color rgb <0.9, 0.6, 0.3> }
  normal { crackle 0.8 scale 0.3 }
  finish { phong 0.8 phong_size 60 }
}
box { <0.4, 0.2, -0.5>, <2, 2, 0.5>
  pigment { color rgb <0.6, 0.8, 0.6> }
  normal { crackle 1 solid scale 0.4 }
  finish { phong 0.5 }
}
plane { y, 0
  pigment { color rgb <0.5, 0.7, 0.9> }
  normal { crackle 0.6 form <1, 0, 0> metric 1 scale 0.5 }
}
