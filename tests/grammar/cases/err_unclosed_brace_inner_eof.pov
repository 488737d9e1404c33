camera { location <0, 0, -5> }
sphere { <0, 0, 0>, 1
  finish { phong 1

