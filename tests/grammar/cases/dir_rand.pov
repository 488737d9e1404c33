// seed() and rand() give POV-Ray's own sequence. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare R1 = seed(0);
#declare R2 = seed(12345);
#debug concat(str(rand(R1), 0, 6), " ", str(rand(R1), 0, 6), " ", str(rand(R2), 0, 6), " ", str(rand(R1), 0, 6), "\n")
