camera { location <0, 0, -5> }
sphre { <0, 0, 0>, 1 }
