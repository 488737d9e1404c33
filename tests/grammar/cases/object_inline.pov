object { box { 0, 1 } scale 2 no_shadow }
