sphere { 2*x, 1 translate -y scale <1, 2, 3>*0.5 }
sphere { <1, 2, 3> + <0, 1, 0>/2, 1 }
