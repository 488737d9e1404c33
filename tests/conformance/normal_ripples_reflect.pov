#version 3.7;
// normal_ripples_reflect: ripples (frequency, phase) on a reflecting floor mirroring a checker
// wall, and waves on a reflecting ball.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb 1 }
plane { z, 4 pigment { checker rgb <0.9, 0.2, 0.1>, rgb <0.95, 0.95, 0.9> } }
plane { y, 0
  pigment { color rgb <0.1, 0.2, 0.3> }
  normal { ripples 0.6 frequency 3 phase 0.2 scale 2 }
  finish { reflection 0.7 phong 0.5 }
}
sphere { <1.2, 1, 1>, 1
  pigment { color rgb 0.1 }
  normal { waves 0.5 frequency 2 scale 0.5 }
  finish { reflection 0.8 }
}
