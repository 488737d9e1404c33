// Arrays: any number of dimensions, an initializer or none, elements set one by one. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare A = array[3] {10, 20, 30}
#declare G = array[2][3] { {1, 2, 3}, {4, 5, 6} }
#declare E = array[4]
#declare E[2] = <1, 2, 3>;
#debug concat(str(A[1], 0, 0), " ", str(G[1][2], 0, 0), " ", vstr(3, E[2], ",", 0, 0), "\n")
#debug concat(str(dimensions(G), 0, 0), " ", str(dimension_size(G, 2), 0, 0), "\n")
#ifdef (E[2]) #debug "E[2] set\n" #end
#ifndef (E[0]) #debug "E[0] not set\n" #end
#debug concat(str(defined(E[3]), 0, 0), "\n")
#declare B = A;
#declare B[0] = 99;
#debug concat(str(A[0], 0, 0), " ", str(B[0], 0, 0), " (a copy)\n")
#declare S = array[2] {"x", "y"}
#debug concat(S[0], S[1], "\n")
