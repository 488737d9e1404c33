sphere { 0, 1 pigment { checker warp { repeat <1, 1, 0> } } }
sphere { 0, 1 pigment { checker warp { black_hole 0, 0 } } }
sphere { 0, 1 pigment { checker warp { cylindrical } } }
