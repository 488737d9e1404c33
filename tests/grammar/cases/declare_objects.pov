#declare S = sphere { 0, 1 pigment { rgb 1 } }
#declare B = box { 0, 1 }
#declare O = object { S translate y }
