#declare Ball = sphere { 0, 1 }
object { Ball }
object { Ball translate <2, 0, 0> pigment { rgb <0, 0, 1> } }
