sphere { 0, 1 finish { rgb <1, 0, 0> } }
