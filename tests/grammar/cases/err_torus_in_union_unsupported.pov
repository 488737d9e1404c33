union {
  sphere { 0, 1 }
  torus { 1, 0.25 }
}
