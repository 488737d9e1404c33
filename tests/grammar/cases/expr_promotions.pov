// Promotions as written in the source: lower/ applies them; the AST keeps what was written.
sphere { 1, 0.5 scale 2 }
sphere { <1, 2>, 1 }
background { rgbf <1, 0, 0> }
