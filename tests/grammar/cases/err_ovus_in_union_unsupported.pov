union {
  sphere { 0, 1 }
  ovus { 1, 0.65 }
}
