#version 3.7;
// img_map_gamma: how POV-Ray 3.7 decodes image files for an image_map: a PNG's gAMA chunk
// (1/2.2), a PNG without one (sRGB), `gamma 2.2` and `gamma 1.0` overriding it, a JPEG and a
// PPM (sRGB); all of the same smooth 16 x 12 picture, interpolated.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
#declare Flat = finish { ambient 1 diffuse 0 };
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_gamma.png" interpolate 2 } } finish { Flat }
  scale <2, 1.5, 1> translate <-3.3, 0.3, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_gamma.png" gamma 1.0 interpolate 2 } } finish { Flat }
  scale <2, 1.5, 1> translate <-1, 0.3, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "data/img_rgb.png" interpolate 2 } } finish { Flat }
  scale <2, 1.5, 1> translate <1.3, 0.3, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { jpeg "data/img_smooth.jpg" interpolate 2 } } finish { Flat }
  scale <2, 1.5, 1> translate <-3.3, -1.8, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { ppm "data/img_smooth.ppm" gamma 2.2 interpolate 2 } } finish { Flat }
  scale <2, 1.5, 1> translate <-1, -1.8, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { ppm "data/img_smooth.ppm" interpolate 2 } } finish { Flat }
  scale <2, 1.5, 1> translate <1.3, -1.8, 0> }
