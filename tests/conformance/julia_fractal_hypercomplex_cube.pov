#version 3.7;
// julia_fractal, hypercomplex cube: POV-Ray 3.7 iterates z^2 + c for it as for sqr, with a march
// step estimate of its own (the gradient without its powers of 2); a coarse and a fine precision.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1.4 pigment { checker color rgb 0.8 color rgb 0.4 } }
julia_fractal { <-0.745, 0, 0.113, 0.05> hypercomplex cube max_iteration 9 precision 5
  pigment { color rgb <0.9, 0.5, 0.6> } finish { phong 0.5 }
  rotate <135, -30, 0> translate <-1.3, 0, 0> }
julia_fractal { <0.2, 0.1, 0.59, -0.2> cube hypercomplex max_iteration 7 precision 40
  pigment { color rgb <0.4, 0.7, 0.9> } finish { phong 0.5 } rotate <83, 0, -70> translate <1.4, 0, 0> }
