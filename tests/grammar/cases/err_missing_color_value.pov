sphere { 0, 1 pigment { color rgb } }
