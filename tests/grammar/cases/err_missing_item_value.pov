sphere { 0, 1 finish { phong } }
