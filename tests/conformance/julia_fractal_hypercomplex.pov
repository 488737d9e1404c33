#version 3.7;
// julia_fractal, hypercomplex sqr (its own bounding sphere of radius 4 and step estimate), and a
// quaternion sqr cut by a slice other than the default one.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1.4 pigment { checker color rgb 0.8 color rgb 0.4 } }
julia_fractal { <-0.745, 0, 0.113, 0.05> hypercomplex sqr max_iteration 9 precision 20
  pigment { color rgb <0.9, 0.5, 0.6> } finish { phong 0.5 }
  rotate <135, -30, 0> translate <-1.3, 0, 0> }
julia_fractal { <0.2, 0.4, -0.3, 0.1> quaternion max_iteration 10 precision 30 slice <0, 0.4, 0, 1>, 0.2
  pigment { color rgb <0.4, 0.8, 0.4> } finish { phong 0.5 } translate <1.4, 0, 0> }
