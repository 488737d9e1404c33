#version 3.7;
// bump_map: a grey PNG's levels as heights (bump_size), without and with interpolate 2, once
// (the plain normal off the image), on a sphere by map_type 1, and a palette image's indices
// (use_index) against its colours' grey.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-5, 6, -6> color rgb 1 }
#declare Grey = pigment { rgb <0.8, 0.75, 0.7> };
box { <0, 0, 0>, <1, 1, 0.01> pigment { Grey } normal { bump_map { png "data/img_grey.png" bump_size 3 } }
  scale <2.2, 1.5, 1> translate <-3.4, 0.4, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { Grey } normal { bump_map { png "data/img_grey.png" interpolate 2 bump_size 5 } }
  scale <2.2, 1.5, 1> translate <-1.1, 0.4, 0> }
box { <-0.3, -0.3, 0>, <1.3, 1.3, 0.01> pigment { Grey } normal { bump_map { png "data/img_grey.png" once interpolate 2 bump_size -4 } }
  scale <1.5, 1.2, 1> translate <1.7, 0.6, 0> }
sphere { 0, 1 pigment { Grey } normal { bump_map { png "data/img_grey.png" map_type 1 interpolate 2 bump_size 4 } }
  rotate y * 30 translate <-2.3, -1.5, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { Grey } normal { bump_map { png "data/img_palette.png" use_index bump_size 0.02 } }
  scale <1.5, 1.5, 1> translate <-0.6, -2.2, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { Grey } normal { bump_map { png "data/img_palette.png" bump_size 1 } rotate z * 20 }
  scale <1.5, 1.5, 1> translate <1.4, -2.2, 0> }
