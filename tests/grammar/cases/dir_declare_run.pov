// 100,000 declarations of a pigment, which needs no ';' after it: looking for the ';' must not
// run the next declaration inside this one (that once overflowed the stack).
#declare I = 0;
#while (I < 100000)
  #declare P = pigment { rgb I }
  #declare I = I + 1;
#end
#debug concat(str(I, 0, 0), "\n")
