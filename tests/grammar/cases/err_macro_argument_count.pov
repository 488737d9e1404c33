#version 3.7;
global_settings { assumed_gamma 1 }
#macro Move(Object, Offset) object { Object translate Offset } #end
Move(sphere { 0, 1 })
