#declare P = <1, 2, 3>;
#declare A = P.x + P.y + P.z;
#declare B = <4, 5, 6>.y;
#declare C = Orange.red + Orange.green + Orange.blue + Orange.filter + Orange.transmit;
#declare D = P.x.y;
