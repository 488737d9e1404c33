#version 3.7;
// img_map_types: image_map's spherical (1), cylindrical (2) and torus (5) map types, without
// interpolation and with interpolate 2 (bilinear) and 4 (normalised distance), on the 16 x 12
// PPM (its samples decoded as sRGB); a cylindrical map `once` (clear above and below).
global_settings { assumed_gamma 1.0 }
background { rgb <0.15, 0.15, 0.2> }
camera { location <0, 1.5, -7> look_at <0, 0.2, 0> }
light_source { <-3, 6, -8> color rgb 1 }
#declare Flat = finish { ambient 0.6 diffuse 0.5 };
sphere { 0, 1 pigment { image_map { ppm "data/img_smooth.ppm" map_type 1 } } finish { Flat }
  rotate y * 40 translate <-2.4, 1.4, 0> }
sphere { 0, 1 pigment { image_map { ppm "data/img_smooth.ppm" map_type 1 interpolate 2 } } finish { Flat }
  rotate y * 40 translate <0, 1.4, 0> }
sphere { 0, 1 pigment { image_map { ppm "data/img_smooth.ppm" map_type 1 interpolate 4 } } finish { Flat }
  rotate <30, 40, 0> translate <2.4, 1.4, 0> }
cylinder { <0, -0.5, 0>, <0, 1.5, 0>, 0.8 pigment { image_map { ppm "data/img_smooth.ppm" map_type 2 once } }
  finish { Flat } rotate y * 30 translate <-2.3, -1.2, 0> }
cylinder { <0, 0, 0>, <0, 1, 0>, 0.8 pigment { image_map { ppm "data/img_smooth.ppm" map_type 2 interpolate 2 } }
  finish { Flat } rotate y * -20 translate <0, -1.2, 0> }
torus { 1, 0.4 pigment { image_map { ppm "data/img_smooth.ppm" map_type 5 interpolate 2 } } finish { Flat }
  rotate x * -50 scale 0.9 translate <2.4, -0.8, 0> }
