#version 3.7;
// mat_material: material { texture { ... } interior { ... } } on an object (glass with its ior),
// a declared material, `material { NAME scale ... }` moving its texture, a material's two
// textures layered, and a material laid over an object's own texture.
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.4, -6.5> look_at <0, 0.8, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.6> } }
box { <-5, 0, 3>, <5, 4, 3.2> pigment { gradient x color_map { [0 rgb <1, 0.5, 0>] [0.5 rgb <1, 1, 1>] [1 rgb <0.1, 0.6, 0.1>] } scale 2 } }
#declare Glass = material {
  texture { pigment { color rgbf <0.9, 1, 0.9, 0.9> } finish { phong 0.8 reflection 0.1 } }
  interior { ior 1.5 }
};
#declare Striped = material {
  texture { pigment { color rgb <0.8, 0.2, 0.1> } finish { phong 0.5 } }
  texture { pigment { gradient y color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [0.5 rgb <1, 1, 1>] [1 rgb <1, 1, 1>] } scale 0.25 } }
};
sphere { <-2.1, 1, 0>, 0.95 material { Glass } }
sphere { <0, 1, 0>, 0.95 material { Striped scale 2 rotate z*30 } }
sphere { <2.1, 1, 0>, 0.95
  pigment { color rgb <0.1, 0.2, 0.9> }
  material { texture { pigment { checker color rgbt <1, 1, 1, 1> color rgb <1, 0.9, 0.1> scale 0.3 } } }
}
sphere { <0.9, 0.5, -2>, 0.5 material { texture { pigment { color rgbt <1, 0.7, 0.7, 0.8> } } interior { ior 1.33 } } }
