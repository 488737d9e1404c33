#version 3.7;
global_settings { assumed_gamma 1 }
#declare Count = 2;
#error concat("stopped with Count = ", str(Count, 0, 0))
sphere { 0, 1 }
