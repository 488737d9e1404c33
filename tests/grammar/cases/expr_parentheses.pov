#declare A = (1 + 2) * 3;
#declare B = -(4 - (5));
#declare C = ((1));
