#declare P = pigment { color rgb <0, 1, 0> }
#declare Fin = finish { phong 1 }
#declare T = texture { pigment { P } finish { Fin } }
#declare I = interior { ior 1.5 }
