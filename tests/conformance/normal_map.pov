#version 3.7;
// normal_map: a gradient's normal_map blending marble into a scalloped gradient, wood's
// normal_map with a hard edge, a checker of two normals, a hexagon of three; #default's
// bump_size reaches the entries.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -31> right x*4/3 direction 3*z }
light_source { <200, 200, -100> color rgb 1 }
#default {
  pigment { rgb 1 }
  normal { bump_size 1.5 }
  finish { phong 0.8 phong_size 200 }
}
box { <-2, -2, 0>, <2, 2, 1>
  normal { gradient x normal_map { [0.3 marble turbulence 0.5] [0.7 gradient y scallop_wave scale 0.3] }
    translate -3*x scale 2 }
  translate <-3, 5.5, 0>
}
box { <-2, -2, 0>, <2, 2, 1>
  normal { wood normal_map { [0.5 marble turbulence 0.5] [0.5 radial sine_wave frequency 10 rotate x*90] } }
  translate <3, 5.5, 0>
}
box { <-2, -2, 0>, <2, 2, 1>
  normal { checker normal { marble turbulence 0.5 } normal { radial sine_wave frequency 10 rotate x*90 } }
  translate <-3, 1, 0>
}
box { <-2, -2, 0>, <2, 2, 1>
  normal { hexagon normal { bumps 0.8 scale 0.2 }, normal { dents 2 scale 0.3 }, normal { gradient y 1 }
    rotate x*90 scale 0.7 }
  translate <3, 1, 0>
}
