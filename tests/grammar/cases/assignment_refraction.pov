// The assignment's refraction example, with the center the assignment's text leaves out.
sphere{ <0,0,0>, 1
pigment{ rgbf<1.0,1.0,1.0,0.5> }
interior {ior 1.5}

}
