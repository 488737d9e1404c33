#declare T_Stone = texture { pigment { rgb 0.5 } }
sphere { 0, 1 texture { T_Stone } }
object { Rock texture { T_Stone finish { phong 1 } } }
