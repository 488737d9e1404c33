// POV-Ray 3.1 put refraction and ior in finish.
sphere { 0, 1
  pigment { rgbf <1, 1, 1, 0.9> }
  finish { refraction 1 ior 1.33 }
}
