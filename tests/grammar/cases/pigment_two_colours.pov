// A pigment holds one colour, alone or after a declared pigment; POV-Ray 3.7.0.10 stops at a
// second colour ("Cannot parse input"): checked with povray on each of these pigments.
#declare P = pigment { rgb 1 }
#declare C = rgb <0, 1, 0>;
#declare Fine1 = pigment { P color rgb 0.5 }
#declare Fine2 = pigment { P C }
#declare Bad1 = pigment { color rgb 1 color rgb 0.5 }
#declare Bad2 = pigment { C rgb 1 }
