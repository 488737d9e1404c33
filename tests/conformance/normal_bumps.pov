#version 3.7;
// normal_bumps: the bumps normal on a ball (with a phong highlight) and on the floor, each
// scaled; the floor's written in a texture, the ball's directly in the object.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-5, 8, -6> color rgb 1 }
sphere { <0, 1, 0>, 1
  pigment { color rgb <0.9, 0.6, 0.3> }
  normal { bumps 0.8 scale 0.2 }
  finish { phong 0.8 phong_size 60 }
}
plane { y, 0
  texture {
    pigment { color rgb <0.5, 0.7, 0.9> }
    normal { bumps 0.5 scale 0.3 }
  }
}
