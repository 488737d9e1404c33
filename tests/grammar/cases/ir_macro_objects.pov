// A macro makes a row of boxes with #local values; its parameters are copies.
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Row(N, Height)
  #local I = 0;
  #while (I < N)
    box { <I, 0, 0>, <I + 0.5, Height, 0.5> }
    #local I = I + 1;
  #end
#end
Row(2, 1)
Row(1, 3)
