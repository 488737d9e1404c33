#version 3.7;
// tex_pattern_list: patterns whose entries are textures, each lit with its own pigment, finish
// and normal: checker of two textures (one bumpy, one with phong) moved with the pattern, hexagon
// of three, brick of two with brick_size and mortar, and tiles (its first texture layered).
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.7, 0> }
light_source { <-4, 7, -6> color rgb <1, 1, 1> }
#declare Red = texture { pigment { color rgb <0.9, 0.15, 0.1> } finish { phong 0.9 phong_size 30 } }
#declare Bumpy = texture { pigment { color rgb <0.9, 0.9, 0.8> } normal { bumps 0.7 scale 0.08 } }
plane { y, 0 texture { checker texture { Red } texture { Bumpy } scale 0.8 rotate y*20 } }
sphere { <-2.1, 1, 0>, 0.95
  texture { hexagon
    texture { pigment { color rgb <0.1, 0.3, 0.9> } finish { specular 0.7 roughness 0.02 } }
    texture { Bumpy }
    texture { pigment { color rgb <0.2, 0.8, 0.2> } finish { ambient 0.3 } }
    scale 0.25 rotate x*-70 }
}
sphere { <0, 1, 0>, 0.95
  texture { brick texture { pigment { color rgb <0.7, 0.7, 0.6> } } texture { Red }
    brick_size <0.5, 0.2, 0.3> mortar 0.05 translate <0.1, 0.05, 0> }
}
sphere { <2.1, 1, 0>, 0.95
  texture { tiles {
      texture { pigment { color rgb <1, 0.8, 0> } }
      texture { pigment { gradient y color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [0.5 rgb <0.3, 0, 0.3>] [1 rgb <0.3, 0, 0.3>] } scale 0.1 } }
      tile2
      texture { pigment { color rgb <0.1, 0.6, 0.6> } finish { phong 0.6 } }
    } scale 0.4 }
}
