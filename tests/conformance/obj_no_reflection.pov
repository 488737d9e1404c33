#version 3.7;
// obj_no_reflection: no_reflection balls are seen by the camera and cast shadows but are not
// seen in a mirror behind them, nor in a mirror ball; one seen through a glass ball is seen.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.3, 0> }
light_source { <-3, 6, -5> color rgb <1, 1, 1> }
plane { y, -1 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.6> } }
box { <-3, -1, 2>, <3, 2.5, 2.2> pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { <-1.2, 0, -0.5>, 0.8 pigment { color rgb <0.9, 0.2, 0.2> } no_reflection }
sphere { <1.5, 0, 0>, 0.9 pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
sphere { <0.4, -0.5, -1.2>, 0.5 pigment { color rgb <0.2, 0.8, 0.2> } no_reflection }
sphere { <-0.5, -0.6, -3>, 0.4 pigment { color rgbf <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 }
         interior { ior 1.3 } }
