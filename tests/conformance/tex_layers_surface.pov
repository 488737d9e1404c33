#version 3.7;
// tex_layers_surface: what layers do besides colour: a layer's own normal (a bumpy top over a
// smooth mirror, a smooth top over a bumpy bottom), each layer's reflection by its own normal
// and weight, and glass seen through two transparent layers (the refracted ray filtered by
// both, bent by the top layer's normal).
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.2, -6.5> look_at <0, 0.9, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.6> } }
box { <-5, 0, 3>, <5, 4, 3.2> pigment { gradient x color_map { [0 rgb <1, 0.5, 0>] [0.5 rgb <1, 1, 1>] [1 rgb <0.1, 0.6, 0.1>] } scale 2 } }
sphere { <-2.1, 1, 0>, 0.95
  texture { pigment { color rgb <0.2, 0.2, 0.2> } finish { reflection 0.6 } }
  texture { pigment { bozo color_map { [0 rgbt <1, 1, 1, 1>] [0.6 rgbt <1, 1, 1, 1>] [0.6 rgbt <0.9, 0.6, 0.1, 0.2>] [1 rgbt <0.9, 0.6, 0.1, 0>] } scale 0.3 }
            normal { bumps 0.8 scale 0.1 } finish { phong 0.6 } }
}
sphere { <0, 1, 0>, 0.95
  texture { pigment { color rgb <0.8, 0.1, 0.1> } normal { dents 1 scale 0.2 } finish { phong 0.9 phong_size 60 } }
  texture { pigment { color rgbt <1, 1, 1, 0.6> } finish { reflection 0.3 diffuse 0.2 } }
}
sphere { <2.1, 1, 0>, 0.95
  texture { pigment { color rgbf <0.6, 1, 0.6, 0.9> } finish { phong 0.5 } }
  texture { pigment { gradient y color_map { [0 rgbt <1, 1, 1, 1>] [0.6 rgbt <1, 1, 1, 1>] [0.6 rgbf <0.3, 0.3, 1, 0.7>] [1 rgbf <0.3, 0.3, 1, 0.7>] } scale 0.4 }
            normal { ripples 0.4 scale 0.3 } finish { reflection 0.1 } }
  interior { ior 1.5 }
}
