// A #local whose value is a macro call ending in ';' inside the macro: the name goes in the scope
// of the #local, not the macro's. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Pick(A) #local Q = A * 2; Q; #end
#macro Outer()
  #local V = Pick(3)
  #debug concat("V ", str(V, 0, 0), "\n")
  #declare G = Pick(5)
#end
Outer()
#debug concat("G ", str(G, 0, 0), " ", str(defined(V), 0, 0), "\n")
#local W = Pick(7)
#debug concat("W ", str(W, 0, 0), "\n")
sphere { 0, 1 }
