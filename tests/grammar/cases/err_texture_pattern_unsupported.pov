// A missing feature inside a texture pattern is reported once, where it is, and reading goes on
// after the texture: in a texture_map entry's pigment, as an entry's item, as the pattern's warp,
// and an unknown word among the pattern's items. The last sphere is read.
sphere { 0, 1 texture { gradient x texture_map { [0 pigment { pavement }] [1 pigment { rgb 1 }] } scale 2 } translate x }
sphere { 0, 1 texture { bozo texture_map { [0 pavement] [1 pigment { rgb 0 }] } scale 2 } translate x }
sphere { 0, 1 texture { bozo texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb 0 }] } warp { spherical } scale 2 } translate x }
sphere { 0, 1 texture { bozo texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb 0 }] } foo 3 } }
sphere { 0, 1 }
