union {
  sphere { 0, 1 }
  julia_fractal { <-0.08, 0.7, 0, 0> }
}
