sphere { <0, 0, 0>, 2.5e-3x }
