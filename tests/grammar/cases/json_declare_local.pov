#declare Ball = sphere { 0, 1 }
#local Size = 2;
object { Ball scale Size }
#version 3.7;
