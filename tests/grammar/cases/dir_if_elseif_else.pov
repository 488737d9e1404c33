// #if, #elseif and #else, nested; conditions are floats, true when not within 1e-10 of 0. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare A = 2;
#if (A = 1)
  #debug "A is 1\n"
#elseif (A = 2)
  #debug "A is 2\n"
  #if (A > 1 & A < 3) #debug "  and between 1 and 3\n" #else #debug "  wrong\n" #end
#elseif (A = 2)
  #debug "never: the first true branch is taken\n"
#else
  #debug "A is something else\n"
#end
#if (0) #debug "0 is false\n" #elseif (1e-11) #debug "1e-11 is false too\n" #else #debug "neither\n" #end
#if (-0.5) #debug "-0.5 is true\n" #end
#if (A) #if (A - 2) #debug "no\n" #else #debug "nested else\n" #end #end
