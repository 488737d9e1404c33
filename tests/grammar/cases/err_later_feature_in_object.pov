sphere { 0, 1 normal { bumps 0.5 } }
