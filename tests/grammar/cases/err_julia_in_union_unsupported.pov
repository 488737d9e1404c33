union {
  sphere { 0, 1 }
  julia_fractal { <-0.083, 0, -0.83, -0.025> }
}
