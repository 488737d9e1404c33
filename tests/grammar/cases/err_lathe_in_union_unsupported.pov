union {
  sphere { 0, 1 }
  lathe { linear_spline 3, <0, 0>, <1, 1>, <0, 2> }
}
