#version 3.7;
// dir_rand_grid: a grid made by nested #for loops, each ball placed and coloured with POV-Ray's
// own rand() streams: the same stream gives the same picture.
// povc-test: width=200 height=150
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0, 6, -9> look_at <0, 0, 0> }
light_source { <-5, 10, -6> color White }
light_source { <6, 4, -2> color Gray40 }
plane { y, -0.5 pigment { color Gray20 } finish { reflection 0.2 } }
#declare Place = seed(42);
#declare Tint = seed(7);
#for (I, -3, 3)
  #for (J, -2, 2)
    #local R = 0.2 + 0.25 * rand(Place);
    sphere { <I * 1.1 + 0.3 * rand(Place), R - 0.5, J * 1.1>, R
      pigment { color rgb <rand(Tint), rand(Tint), rand(Tint)> }
      finish { phong 0.6 }
    }
  #end
#end
