// #switch: the first #case or #range that holds is entered, and the clauses after it run The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
// (their tests skipped) until a #break; #else runs when nothing held, or when run into.
#macro Kind(V)
  #switch (V)
    #case (1)
      #debug "one "
    #case (2)
      #debug "one-or-two "
      #break
    #range (3, 5)
      #debug "three-to-five "
      #break
    #else
      #debug "other "
  #end
  #debug "\n"
#end
Kind(1)
Kind(2)
Kind(4)
Kind(5)
Kind(9)
#switch (7)
  #case (7)
    #debug "seven, "
  #else
    #debug "and the else it ran into\n"
#end
