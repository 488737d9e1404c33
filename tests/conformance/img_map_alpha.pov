#version 3.7;
// img_map_alpha: an RGBA PNG's alpha as transmit; filter all and transmit all added to an
// image without a palette; a palette PNG with a half transparent entry (tRNS), its entries'
// filter and transmit set by index and all at once; a checker behind shows through.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -8> color rgb 1 }
plane { z, 2 pigment { checker rgb <0.9, 0.9, 0.2>, rgb <0.1, 0.3, 0.6> scale 0.5 } finish { ambient 0.8 diffuse 0.3 } }
#declare Flat = finish { ambient 1 diffuse 0 };
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgba.png" } } finish { Flat }
  scale <2, 1.3, 1> translate <-3.2, 0.6, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgb.png" filter all 0.5 } } finish { Flat }
  scale <2, 1.3, 1> translate <-1, 0.6, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgb.png" transmit all 0.6 } } finish { Flat }
  scale <2, 1.3, 1> translate <1.2, 0.6, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_palette.png" } } finish { Flat }
  scale 1.5 translate <-3.2, -1.5, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_palette.png" filter 0, 0.8 transmit 2, 0.5 } }
  finish { Flat } scale 1.5 translate <-1.2, -1.5, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_palette.png" transmit all 0.3 interpolate 2 } }
  finish { Flat } scale 1.5 translate <0.8, -1.5, 0> }
