#version 3.7;
// fin_irid: irid { amount thickness T turbulence T } on lit balls (with a reflection on one) and
// global_settings irid_wavelength.
global_settings { assumed_gamma 1.0 irid_wavelength <0.25, 0.18, 0.14> }
camera { location <0, 1.5, -5> look_at <0, 0.2, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
light_source { <4, 3, -5> color rgb 0.5 }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.3 } }
sphere { <-1.3, 0, 0>, 1 pigment { color rgb <0.6, 0.6, 0.6> } finish { phong 0.5 irid { 0.4 thickness 0.4 } } }
sphere { <1.3, 0, 0>, 1 pigment { color rgb <0.3, 0.4, 0.6> }
         finish { reflection 0.3 irid { 0.5 thickness 0.6 turbulence 0.5 } } }
