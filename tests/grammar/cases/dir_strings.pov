// String functions and comparisons. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare S = "Hello";
#debug concat(S, ", ", strupr("world"), "! ", str(strlen(S), 0, 0), "\n")
#debug concat(substr(S, 2, 3), " ", chr(65), " ", str(asc("a"), 0, 0), " ", str(val("12.5abc"), 0, 1), "\n")
#debug concat(str(3.14159, 0, 2), "|", str(7, 5, 1), "|", str(-7, -6, 0), "\n")
#debug concat(vstr(3, <1, 2.5, 3>, ", ", 0, 1), "\n")
#if (S = "Hello") #debug "equal\n" #end
#if ("abc" < "abd") #debug "less\n" #end
#debug concat(str(strcmp("a", "b"), 0, 0), "\n")
