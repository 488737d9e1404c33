// #break leaves the innermost #while, #for or #macro. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#for (I, 1, 10)
  #if (I = 3) #break #end
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
#declare J = 0;
#while (1)
  #declare J = J + 1;
  #if (J > 4) #break #end
#end
#debug concat("J ", str(J, 0, 0), "\n")
#macro Early(X)
  #debug "in "
  #if (X) #break #end
  #debug "to the end "
#end
Early(1)
Early(0)
#debug "\n"
