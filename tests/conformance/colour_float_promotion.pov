#version 3.7;
// colour_float_promotion: a bare float where a colour is wanted sets all five channels in
// POV-Ray: `color 0.5` is rgbft <0.5,0.5,0.5,0.5,0.5> (half filter, half transmit), whereas
// `color rgb 0.5` is an opaque grey. Left: rgb 0.5; right: 0.5.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
background { color rgb <0.2, 0.4, 0.6> }
sphere { <-1.1, 0, 0>, 0.9 pigment { color rgb 0.5 } }
sphere { <1.1, 0, 0>, 0.9 pigment { color 0.5 } }
box { <-3, -1.5, 2>, <3, -0.3, 2.5> pigment { color rgb <0.9, 0.8, 0.2> } }
