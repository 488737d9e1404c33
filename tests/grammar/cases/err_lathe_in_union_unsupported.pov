union {
  sphere { 0, 1 }
  lathe { linear_spline 2, <0, 0>, <1, 1> }
}
