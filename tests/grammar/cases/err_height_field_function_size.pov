#version 3.7;
// height_field { function W, H { ... } }: an image of at least 2 x 2; an error in the body is
// reported in it; a function calling one of more parameters, or a pigment, is fine.
height_field { function 1, 20 { x * y } smooth }
height_field { function 20, 20 { F(x) } }
#declare G = function(a, b, c, d) { a + d };
height_field { function 20, 20 { G(x, y, z, 1) } }
height_field { function 20, 20 { pigment { rgb 1 } } }
