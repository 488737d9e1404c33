box { 0, 1
  texture {
    pigment { rgb x }
    finish { diffuse 0.8 }
  }
}
