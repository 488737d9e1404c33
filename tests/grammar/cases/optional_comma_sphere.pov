sphere { <0, 0, 0> 1 }
