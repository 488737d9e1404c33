#version 3.7;
global_settings { assumed_gamma 1 }
#macro Ball(Radius)
  sphere { 0, Radius pigment { rgb Colour } }
#end
Ball(1)
