sphere { 0, 1e999 }
