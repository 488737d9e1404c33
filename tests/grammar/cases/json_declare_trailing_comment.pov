// A directive ends at its value or its ';', not at the comment after it.
#declare A = 1 // one
#declare B = pigment { rgb 1 } /* block */
#version 3.7; // last
