#version 3.7;
// normal_waves_count: global_settings { number_of_waves 3 }: ripples and waves from three
// sources instead of ten, on a shiny floor and a ball.
global_settings { assumed_gamma 1.0 number_of_waves 3 }
camera { location <0, 2.5, -5> look_at <0, 0.3, 0> }
light_source { <-4, 8, -5> color rgb 1 }
plane { y, 0
  pigment { color rgb <0.3, 0.5, 0.6> }
  normal { ripples 0.8 frequency 2 }
  finish { phong 0.9 phong_size 20 }
}
sphere { <0, 1, 0>, 1
  pigment { color rgb <0.8, 0.5, 0.3> }
  normal { waves 0.6 frequency 3 scale 0.5 }
  finish { phong 0.9 phong_size 20 }
}
