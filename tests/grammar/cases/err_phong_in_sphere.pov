sphere { <0, 0, 0>, 1
  phong 0.5
}
