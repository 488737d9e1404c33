#version 3.7;
#version 3.1
sphere { 0, 1 }
