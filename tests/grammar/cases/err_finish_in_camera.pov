camera { location <0, 0, -5> finish { phong 1 } }
