#version 3.7;
// map_declared: declared color_map, colour_map and pigment_map values used as
// color_map { NAME } and pigment_map { NAME }; a map copied by #declare, held in an array and
// passed to a macro; the old two-colour entry form in a declared map.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -6> look_at <0, 0, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare Sunset = color_map { [0 rgb <0.9, 0.2, 0.1>] [0.4 rgb <1, 0.8, 0.2>] [0.7 rgb <0.2, 0.3, 0.8>] [1 rgb <0.05, 0.05, 0.2>] };
#declare Bands = colour_map { [0, 0.5 color rgb <1, 1, 1> color rgb <0.6, 0.6, 0.6>] [0.5, 1 color rgb <0.1, 0.4, 0.1> color rgb <0.2, 0.8, 0.2>] };
#declare Copy = Sunset;
#declare Maps = array[2] { Bands, color_map { [0 rgb <0, 0, 0.5>] [1 rgb <0.9, 0.9, 1>] } };
#declare Blend = pigment_map { [0 checker rgb <1, 1, 1> rgb <0.7, 0.1, 0.1> scale 0.25] [0.5 gradient z color_map { Maps[0] } scale 0.3] [1 gradient x color_map { Copy }] };
#macro Striped(M) pigment { gradient y color_map { M } scale 0.5 } #end
plane { z, 1.5 pigment { gradient x color_map { Copy } scale 8 translate -4*x } }
sphere { <-2.1, 0, 0>, 1 Striped(Maps[1]) }
sphere { <0, 0, 0>, 1 pigment { bozo color_map { Bands } scale 0.4 } }
box { <1.2, -1, -0.5>, <3.2, 1, 0.5> pigment { gradient y pigment_map { Blend } scale 2 translate -y } }
