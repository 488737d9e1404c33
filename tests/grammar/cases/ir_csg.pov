// A top-level union is placed as its children; a difference is an intersection node over
// parts, the later ones inverted; clipped_by makes a node of one child with its clip.
union { sphere { 0, 1 } box { 0, 1 pigment { rgb <0, 1, 0> } } pigment { rgb <1, 0, 0> } }
difference { sphere { 0, 1 } cylinder { -x, x, 0.5 } translate <0, 2, 0> }
sphere { 0, 1 clipped_by { plane { y, 0 } } }
