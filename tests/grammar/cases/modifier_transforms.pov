box { 0, 1
  translate <1, 2, 3>
  rotate <0, 45, 0>
  scale <1, 2, 1>
  scale 0.5
  matrix <1, 0, 0,
          0, 1, 0,
          0, 0, 1,
          0, 0, 0>
}
