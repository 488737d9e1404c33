// Keywords are lower case.
Sphere { <0, 0, 0>, 1 }
