sphere{ 1
pigment{ rgbf<1.0,1.0,1.0,0.5> }
interior {ior 1.5}

}
