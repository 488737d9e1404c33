#declare Ball = sphere { 0, 1 }
object { Ball
