// A loop makes the objects: three spheres along x, their colours from the loop variable.
#version 3.7;
global_settings { assumed_gamma 1 }
#for (I, 0, 2)
  sphere { <I * 2, 0, 0>, 0.5 pigment { rgb <I / 2, 0, 1 - I / 2> } }
#end
