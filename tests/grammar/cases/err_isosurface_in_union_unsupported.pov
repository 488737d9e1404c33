union {
  sphere { 0, 1 }
  isosurface { function { x } }
}
