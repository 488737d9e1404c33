#declare M = color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }
#declare P = pigment_map { [0 rgb 1] [0.5 M] [1 checker] }
sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 1] [1 rgb 0 } } }
