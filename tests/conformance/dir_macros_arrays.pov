#version 3.7;
// dir_macros_arrays: objects made by macros from an array of colours, a #while loop, a
// #switch, and values returned through a macro's parameters.
// povc-test: width=200 height=150
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "finish.inc"
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color White }
#declare Colours = array[4] { Red, Orange, Yellow, SkyBlue }
#macro Column(Index, Height)
  #local C = Colours[mod(Index, dimension_size(Colours, 1))];
  cylinder { <Index - 1.5, 0, 0>, <Index - 1.5, Height, 0>, 0.35 pigment { color C } finish { Shiny } }
  #switch (Index)
    #case (0)
      sphere { <Index - 1.5, Height + 0.4, 0>, 0.4 pigment { color C } }
      #break
    #range (1, 2)
      box { <Index - 1.85, Height, -0.35>, <Index - 1.15, Height + 0.5, 0.35> pigment { color C } }
      #break
    #else
      cone { <Index - 1.5, Height, 0>, 0.4, <Index - 1.5, Height + 0.8, 0>, 0 pigment { color C } }
  #end
#end
#macro Tallest(A, B, Out) #declare Out = max(A, B); #end
#declare Top = 0;
#declare K = 0;
#while (K < 4)
  #declare H = 1 + K * 0.5;
  Column(K, H)
  Tallest(Top, H, Top)
  #declare K = K + 1;
#end
plane { y, 0 pigment { color Gray30 } }
box { <-3, Top + 1.2, 1>, <3, Top + 1.3, 1.1> pigment { color White } }
