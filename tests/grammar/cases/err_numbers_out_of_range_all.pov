// Every bad number is reported, not only the first.
#declare A = 1e999;
#declare B = <1, -2E400, 3>;
