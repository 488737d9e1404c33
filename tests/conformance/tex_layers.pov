#version 3.7;
// tex_layers: layered textures, each layer lit with its own pigment and finish and seen through
// the filter and transmit of the layers above it: a transmitting striped layer with phong over
// an opaque red, a filtering bozo over a green with specular, a declared texture of three layers
// (patterned and plain), an object's texture over a declared one, and a floating pane of two
// transparent layers whose shadow is filtered by both.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.4, -6.5> look_at <0, 0.8, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
light_source { <5, 3, -4> color rgb <0.4, 0.4, 0.5> }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.35, 0.35, 0.35> } }
sphere { <-2.1, 1, 0>, 0.95
  texture { pigment { color rgb <1, 0.1, 0.1> } finish { diffuse 0.8 } }
  texture {
    pigment { gradient y color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [0.5 rgbt <0.2, 0.3, 1, 0.3>] [1 rgbt <0.2, 0.3, 1, 0.3>] } scale 0.35 }
    finish { phong 0.8 ambient 0.25 }
  }
}
sphere { <0, 1, 0>, 0.95
  texture { pigment { color rgb <0.1, 0.9, 0.2> } finish { specular 0.6 roughness 0.02 } }
  texture { pigment { bozo color_map { [0 rgbf <1, 1, 0, 0.9>] [1 rgbf <1, 0, 1, 0.2>] } scale 0.4 } finish { diffuse 0.9 } }
}
#declare Three = texture { pigment { color rgb <0.9, 0.8, 0.2> } finish { ambient 0.05 } }
  texture { pigment { marble turbulence 0.5 color_map { [0 rgbt <0.5, 0.2, 0, 0.6>] [1 rgbt <1, 1, 1, 1>] } } }
  texture { pigment { checker color rgbt <0, 0, 0, 1> color rgbt <0.3, 0, 0.6, 0.2> scale 0.3 } finish { phong 0.5 } };
sphere { <2.1, 1, 0>, 0.95 texture { Three } }
sphere { <0.9, 0.45, -1.9>, 0.45
  texture { Three }
  texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.7 rgbt <1, 1, 1, 1>] [0.7 rgb <0, 0.5, 0.5>] [1 rgb <0, 0.5, 0.5>] } scale 0.25 } }
}
box { <-2.4, 1.7, -3.2>, <-0.6, 1.72, -1.4>
  texture { pigment { color rgbf <1, 0.3, 0.3, 0.8> } }
  texture { pigment { checker color rgbt <1, 1, 1, 1> color rgbt <0.2, 0.2, 1, 0.5> scale 0.3 } }
}
