sphere { 0, sqrt 2 }
