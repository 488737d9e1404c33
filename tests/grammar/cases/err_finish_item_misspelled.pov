sphere { 0, 1 finish { phong 1 phong_siz 30 } }
