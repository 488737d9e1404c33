#version 3.7;
// light_fade: fade_distance and fade_power (POV-Ray: 2 / (1 + (d / fade_distance)^fade_power)),
// linear and quadratic fading, and a fade_distance without fade_power (no fading).
global_settings { assumed_gamma 1.0 }
camera { location <0, 10, -6> look_at <0, 0, 1> }
light_source { <-4, 1.5, 0> color rgb <1.5, 0.9, 0.5> fade_distance 2 fade_power 1 }
light_source { <4, 1.5, 0> color rgb <0.5, 0.9, 1.5> fade_distance 3 fade_power 2 }
light_source { <0, 8, 6> color rgb 0.2 fade_distance 1 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <0, 1, 0>, 1 pigment { color rgb 1 } }
