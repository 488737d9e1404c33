#version 3.7;
global_settings { assumed_gamma 1 }
#decalre R = 1;
