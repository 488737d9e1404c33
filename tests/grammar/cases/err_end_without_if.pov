#version 3.7;
global_settings { assumed_gamma 1 }
#end
sphere { 0, 1 }
