#version 3.7;
// obj_reuse: a declared object reused with object { NAME ... } and extra modifiers: moved,
// re-coloured, squashed and given a finish; a declared object that wraps another; and an
// object written inline inside object { }.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.3, 0> }
light_source { <-4, 6, -6> color rgb <1, 1, 1> }
#declare Ball = sphere { <0, 0, 0>, 0.7 pigment { color rgb <0.9, 0.2, 0.2> } }
object { Ball translate <-2, 0, 0> }
object { Ball pigment { color rgb <0.2, 0.8, 0.3> } }
object { Ball scale <1, 0.5, 1> translate <2, 0, 0> finish { phong 0.9 phong_size 10 } }
#declare Small = object { Ball scale 0.5 pigment { color rgb <0.3, 0.4, 1> } }
object { Small translate <-1, 1.5, 0> }
object { Small translate <1, 1.5, 0> finish { ambient 0.6 } }
object { box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> } pigment { color rgb <0.9, 0.9, 0.2> } rotate y*45 translate <0, -1.2, -1> }
