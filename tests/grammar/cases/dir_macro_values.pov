// A macro's body is pasted where it is called: Two()*3 is 1+1*3; a lone name passed to a The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
// macro is passed by reference, so the macro can assign to it (#declare or #local alike).
#macro Two() 1+1 #end
#debug concat(str(Two()*3, 0, 0), " ", str((Two())*3, 0, 0), "\n")
#macro Set(P, V) #declare P = V; #end
#macro SetLocal(P) #local P = 42; #end
#declare Q = 1;
Set(Q, 7)
#debug concat("Q ", str(Q, 0, 0), "\n")
SetLocal(Q)
#debug concat("Q ", str(Q, 0, 0), "\n")
Set(Q + 0, 9)
#debug concat("Q ", str(Q, 0, 0), " (an expression is passed by value)\n")
#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
#debug concat("5! = ", str(Fact(5), 0, 0), "\n")
#macro Pair() 1, 2 #end
#declare V = <Pair(), 3>;
#debug concat(vstr(3, V, ",", 0, 0), "\n")
#macro NoCommas(A B C) #debug concat(str(A + B + C, 0, 0), "\n") #end
NoCommas(1 2 3)
