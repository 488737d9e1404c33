#version 3.7;
// img_map_gif: GIF images (tools/make-height-images.py): a palette with a transparent entry in
// an image_map, nearest and interpolated, its filter by index; an interlaced GIF, whose rows
// POV-Ray 3.7.0.10 keeps in file order; a GIF's indices as a bump_map (use_index) and as a
// height field's heights (index times 256).
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.3, 0.35> }
camera { location <0, 0.3, -6> look_at <0, 0, 0> }
light_source { <-3, 5, -6> color rgb 1 }
#declare Flat = finish { ambient 1 diffuse 0 };
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { gif "data/img_palette.gif" } } finish { Flat }
  scale <2, 1.5, 1> translate <-3.3, 0.4, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { gif "data/img_palette.gif" interpolate 2 filter 1, 0.6 } }
  finish { Flat } scale <2, 1.5, 1> translate <-1, 0.4, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { "data/img_interlaced.gif" } } finish { Flat }
  scale <2, 1.5, 1> translate <1.3, 0.4, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { rgb 0.8 } normal { bump_map { gif "data/img_palette.gif" use_index bump_size 0.3 } }
  scale <2, 1.5, 1> translate <-3.3, -1.7, 0> }
height_field { gif "data/img_interlaced.gif" pigment { rgb <0.9, 0.7, 0.4> }
  translate <-0.5, 0, -0.5> scale <2.4, 0.6, 2> rotate x * -20 translate <0.6, -1.9, 0.5> }
