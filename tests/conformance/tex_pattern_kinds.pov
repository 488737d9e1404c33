#version 3.7;
// tex_pattern_kinds: texture patterns made of a function, crackle (default and with its options)
// and mandel with an exponent: the patterns of the other branches in a texture_map.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at 0 }
light_source { <-4, 8, -7> color rgb 1 }
sphere { 0, 1 texture { function { abs(x) } texture_map { [0 pigment { rgb <1,0,0> }] [1 pigment { rgb <0,0,1> } finish { phong 1 }] } } }
sphere { <2,0,0>, 1 texture { crackle texture_map { [0 pigment { rgb <1,1,0> }] [1 pigment { rgb <0,1,1> }] } } }
sphere { <-2,0,0>, 1 texture { mandel 30 exponent 3 texture_map { [0 pigment { rgb <1,1,1> }] [1 pigment { rgb <0,0.5,0> }] } scale 0.5 } }
sphere { <0,1.6,0>, 0.6 texture { crackle form <1,0,0> metric 1 texture_map { [0 pigment { rgb <1,0.5,0> }] [1 pigment { rgb <0,0,0.5> }] } } }
