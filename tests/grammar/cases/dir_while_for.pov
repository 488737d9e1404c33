// #while runs while its condition holds; #for counts from Start to End by Step (1 unless The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
// given), End included, and leaves its variable at the value that failed the test.
#declare I = 0;
#while (I < 3)
  #debug concat("while ", str(I, 0, 0), "\n")
  #declare I = I + 1;
#end
#for (J, 1, 3)
  #for (K, 10, 0, -5)
    #debug concat("for ", str(J, 0, 0), " ", str(K, 0, 0), "\n")
  #end
#end
#debug concat("J after the loop: ", str(J, 0, 0), "\n")
#for (F, 0, 1, 0.25) #debug concat(str(F, 0, 2), " ") #end
#debug "\n"
#for (N, 5, 1) #debug "not run\n" #end
#debug concat("N: ", str(N, 0, 0), "\n")
