// POV-Ray 3.7.0.10 stops at '#macro M(M)' with "Cannot parse input" before running anything;
// povc says which parameter.
#macro Ring(Count, Ring) sphere { 0, Count } #end
Ring(1, 2)
