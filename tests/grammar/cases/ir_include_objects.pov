// An include file's objects join the scene; its #local ends with it, its #declare does not.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "inc/pair.inc"
#ifdef (Gap) box { 0, 1 } #end
box { <0, 0, 0>, <Pair_Width, 1, 1> }
