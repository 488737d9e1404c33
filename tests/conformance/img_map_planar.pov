#version 3.7;
// img_map_planar: image_map's planar mapping (map_type 0) of an 8 x 6 RGB PNG without gamma
// chunks (decoded as sRGB): the unit square in x and y with the image's top row at y = 1,
// repeated beyond it, `once` (clear, so the background shows, off the square), scaled and
// rotated with the object, and seen with and without lighting.
global_settings { assumed_gamma 1.0 }
background { rgb <0.1, 0.1, 0.3> }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -8> color rgb 1 }
#declare Flat = finish { ambient 1 diffuse 0 };
// The square alone, then repeated twice each way.
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "data/img_rgb.png" } } finish { Flat }
  scale 1.6 translate <-3.2, 0.3, 0> }
box { <-1, -1, 0>, <1, 1, 0.1> pigment { image_map { png "data/img_rgb.png" } scale 0.5 } finish { Flat }
  scale 0.8 translate <-0.3, 1.1, 0> }
// once: the image on the unit square only, clear around it.
box { <-0.5, -0.5, 0>, <1.5, 1.5, 0.1> pigment { image_map { png "data/img_rgb.png" once } } finish { Flat }
  scale 0.9 translate <1.5, 0.4, 0> }
// Lit, on a rotated box, and on the floor (x and z, by a rotation).
box { <0, 0, 0>, <1, 1, 1> pigment { image_map { png "data/img_rgb.png" } } rotate <20, -30, 0>
  scale 1.3 translate <-2.3, -1.9, 0> }
plane { y, -1.6 pigment { image_map { png "data/img_rgb.png" } rotate x * 90 scale 2 } }
