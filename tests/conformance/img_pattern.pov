#version 3.7;
// img_pattern: image_pattern's grey as a pattern value (no gamma: the stored levels) through a
// colour_map, with interpolate 2, once (0 off the image), an RGBA image's alpha (use_alpha),
// a pigment_map, and as a normal's slope pattern.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -8> color rgb 1 }
#declare Flat = finish { ambient 1 diffuse 0 };
box { <0, 0, 0>, <1, 1, 0.01>
  pigment { image_pattern { png "data/img_grey.png" } color_map { [0 rgb <0, 0, 0.5>] [0.5 rgb <1, 0.2, 0>] [1 rgb <1, 1, 0.6>] } }
  finish { Flat } scale <2.2, 1.5, 1> translate <-3.4, 0.4, 0> }
box { <0, 0, 0>, <1, 1, 0.01>
  pigment { image_pattern { png "data/img_grey.png" interpolate 2 } color_map { [0 rgb 0] [1 rgb <0.2, 1, 0.4>] } }
  finish { Flat } scale <2.2, 1.5, 1> translate <-1.1, 0.4, 0> }
box { <-0.3, -0.3, 0>, <1.3, 1.3, 0.01>
  pigment { image_pattern { png "data/img_grey.png" once } color_map { [0 rgb <0.6, 0, 0.6>] [1 rgb 1] } }
  finish { Flat } scale <1.5, 1.2, 1> translate <1.7, 0.6, 0> }
box { <0, 0, 0>, <1, 1, 0.01>
  pigment { image_pattern { png "data/img_rgba.png" use_alpha } color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }
  finish { Flat } scale <2.2, 1.5, 1> translate <-3.4, -1.8, 0> }
box { <0, 0, 0>, <1, 1, 0.01>
  pigment { image_pattern { png "data/img_grey.png" } pigment_map { [0 checker rgb 1, rgb 0 scale 0.1] [1 rgb <1, 0.5, 0>] } }
  finish { Flat } scale <2.2, 1.5, 1> translate <-1.1, -1.8, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { rgb 0.8 }
  normal { image_pattern { png "data/img_grey.png" interpolate 2 } 2 }
  scale <2.2, 1.5, 1> translate <1.3, -1.8, 0> }
