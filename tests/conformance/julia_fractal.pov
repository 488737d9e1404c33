#version 3.7;
// julia_fractal, quaternion: sqr (the default map and algebra, 20 iterations) and cube with
// max_iteration and precision, one scaled and turned; each shadows the floor.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1.4 pigment { checker color rgb 0.8 color rgb 0.4 } }
julia_fractal { <-0.083, 0.0, -0.83, -0.025>
  pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.5 } translate <-1.3, 0, 0> }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 8 precision 15
  pigment { color rgb <0.3, 0.6, 0.9> } finish { phong 0.5 }
  scale 1.3 rotate <20, 40, 0> translate <1.4, 0, 0> }
