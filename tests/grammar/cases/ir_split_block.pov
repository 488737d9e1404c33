// POV-Ray's macros and #if branches are text: a branch may open a block that is closed after
// the #end (shapes.inc's Bevelled_Text does this with merge and union).
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Round = true;
#if (Round) sphere { #else box { #end
  0, 1 pigment { rgb 1 }
}
#macro Start(Kind) #if (Kind = 1) cylinder { 0, y, #else cone { 0, 1, y, #end #end
Start(1) 0.5 }
Start(2) 0 }
