#declare A = 1 + 2 * 3 - 4 / 5;
#declare B = 8 / 4 / 2;
#declare C = 1 - 2 - 3;
