// ambient and reflection take a colour as well as a float.
sphere { 0, 1
  finish { ambient rgb <0.1, 0.2, 0.3> reflection color rgb <0.5, 0.5, 0> }
}
sphere { 0, 1
  finish { ambient 0.3 reflection <1, 0, 0> }
}
