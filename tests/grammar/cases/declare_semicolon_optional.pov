#declare A = 1
#declare B = 2;
#local C = <1, 2, 3>
sphere { 0, A }
