sphere { 0, 1
  pigment { color rgb <1, 0.5, 0> }
  finish { phong 0.9 phong_size 60 }
}
