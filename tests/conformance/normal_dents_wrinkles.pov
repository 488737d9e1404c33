#version 3.7;
// normal_dents_wrinkles: dents (amount after a comma) and wrinkles (bump_size) on two balls,
// quilted with control0/control1 on the floor; specular highlights.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -4.5> look_at <0, 0.7, 0> }
light_source { <-4, 7, -6> color rgb 1 }
sphere { <-1.1, 1, 0>, 1
  pigment { color rgb <0.8, 0.8, 0.6> }
  normal { dents, 0.9 scale 0.3 }
  finish { specular 0.6 roughness 0.02 }
}
sphere { <1.1, 1, 0>, 1
  pigment { color rgb <0.6, 0.8, 0.6> }
  normal { wrinkles bump_size 0.7 scale 0.4 }
  finish { specular 0.6 roughness 0.02 }
}
plane { y, 0
  pigment { color rgb <0.8, 0.6, 0.6> }
  normal { quilted 0.6 control0 0.5 control1 1 scale 0.5 }
}
