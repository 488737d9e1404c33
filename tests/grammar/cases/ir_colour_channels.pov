// POV-Ray 3.7 reads these (its sample scenes drums.inc, float4.pov and shapes.inc do): a colour
// name followed by channel items in a pigment, a comma before a vector's '>', and an object
// made by a macro that calls another macro for it.
#declare White = rgb 1;
#macro Inner(R) sphere { 0, R } #end
#macro Outer(R) Inner(R) #end
sphere { 0, 1 pigment { White filter 0.25 } }
sphere { 0, 1 pigment { rgb <0.2, 0.1, 0.5,> } }
object { Outer(2) pigment { rgb <1, 0, 0> } }
