// #local is local to the macro (or include file) it runs in; #declare changes the most local The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
// existing name, or makes a global one.
#declare A = 1;
#macro M()
  #local A = 2;
  #debug concat("in M: ", str(A, 0, 0), "\n")
  Inner()
  #debug concat("in M after Inner: ", str(A, 0, 0), "\n")
  #declare B = 3;
#end
#macro Inner()
  #declare A = A + 10;
#end
M()
#debug concat("after M: A ", str(A, 0, 0), ", B ", str(B, 0, 0), "\n")
#local C = 5;
#debug concat("C ", str(C, 0, 0), " (#local in the scene file is global)\n")
#undef C
#ifdef (C) #debug "C defined\n" #else #debug "C undefined\n" #end
