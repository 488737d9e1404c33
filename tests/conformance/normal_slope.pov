#version 3.7;
// normal_slope: pigment patterns used as normals (their slope, sampled at their accuracy):
// marble with turbulence, gradient with a sine wave, bozo with a slope_map, onion, agate.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5> look_at <0, 0.6, 0> }
light_source { <-4, 8, -7> color rgb 1 }
sphere { <-1.3, 1, 0>, 0.9
  pigment { color rgb <0.9, 0.9, 0.8> }
  normal { marble 0.8 turbulence 0.5 scale 0.5 }
  finish { phong 0.6 }
}
sphere { <0.9, 1, -0.6>, 0.9
  pigment { color rgb <0.7, 0.8, 0.9> }
  normal { gradient y 1.2 sine_wave frequency 4 accuracy 0.01 }
  finish { phong 0.6 }
}
box { <-3, -0.5, 0.5>, <3, 0, 3>
  pigment { color rgb <0.9, 0.7, 0.5> }
  normal { bozo 1 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.4 }
}
plane { y, -0.2
  pigment { color rgb <0.6, 0.6, 0.7> }
  normal { onion 0.6 scale 0.5 }
}
sphere { <2.4, 0.5, 1.5>, 0.5
  pigment { color rgb <0.8, 0.6, 0.8> }
  normal { agate 0.5 }
}
