#version 3.7;
global_settings { assumed_gamma 1 }
#macro Set(Name, Value) #declare Name = Value; #end
Set(Radius, 2)
