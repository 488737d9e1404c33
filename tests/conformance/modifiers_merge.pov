#version 3.7;
// modifiers_merge: as in POV-Ray, a second finish block changes only the items it names
// (finish { ambient 0.6 } finish { diffuse 0.2 } keeps ambient 0.6); a declared finish or
// texture followed by items is that declaration with those items changed.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
#declare Glow = finish { ambient 0.6 diffuse 0.3 }
#declare Tex = texture { pigment { color rgb <0.2, 0.7, 0.9> } finish { phong 1 phong_size 8 } }
sphere { <-2, 0, 0>, 0.7 pigment { color rgb <0.9, 0.5, 0.2> } finish { ambient 0.6 } finish { diffuse 0.2 } }
sphere { <-0.7, 0, 0>, 0.7 pigment { color rgb <0.9, 0.5, 0.2> } finish { Glow diffuse 0.9 } }
sphere { <0.7, 0, 0>, 0.7 texture { Tex finish { ambient 0.5 } } }
sphere { <2, 0, 0>, 0.7 texture { Tex pigment { color rgb <0.9, 0.3, 0.6> } } finish { phong_size 40 } }
