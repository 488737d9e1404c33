// Two cameras: the grammar keeps both (lower/ warns that the last one wins).
camera {}
camera { location <0, 0, -3> translate <1, 0, 0> rotate <0, 30, 0> scale 2 look_at 0 }
