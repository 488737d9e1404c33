#version 3.7;
global_settings { assumed_gamma 1 }
#if (1)
  #case (1)
#end
