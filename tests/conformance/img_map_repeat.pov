#version 3.7;
// img_map_repeat: image_map's `repeat <a, b>` (a by b images on the unit square) and
// `offset <u, v>` (in images), alone, together and with `once`; a TGA (sRGB, rows bottom up)
// beside the same pixels as a PNG.
global_settings { assumed_gamma 1.0 }
background { rgb <0.2, 0.2, 0.25> }
camera { location <0, 0, -6> look_at <0, 0, 0> }
#declare Flat = finish { ambient 1 diffuse 0 };
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgb.png" repeat <2, 3> } } finish { Flat }
  scale <2, 1.5, 1> translate <-3.3, 0.3, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgb.png" offset <0.3, 0.2> } } finish { Flat }
  scale <2, 1.5, 1> translate <-1, 0.3, 0> }
box { <-0.2, -0.2, 0>, <1.2, 1.2, 0.01> pigment { image_map { png "data/img_rgb.png" repeat <2, 1.5> offset <0.3, -0.2> once } }
  finish { Flat } scale <1.6, 1.2, 1> translate <1.6, 0.5, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { tga "data/img_rgb.tga" } } finish { Flat }
  scale <2, 1.5, 1> translate <-3.3, -1.8, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgb.png" } } finish { Flat }
  scale <2, 1.5, 1> translate <-1, -1.8, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { "data/img_rgb.tga" interpolate 2 repeat <0.5, 0.5> } }
  finish { Flat } scale <2, 1.5, 1> translate <1.3, -1.8, 0> }
