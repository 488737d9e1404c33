#declare A = -2 * -3;
#declare B = - - 1;
#declare C = -x;
#declare D = +4 - -A;
#declare E = -V.x;
