// A float after rgb is promoted by lower/ to all three channels; the AST keeps it as written.
background { rgb 0.5 }
