sphere { 0, 1 pigment { average } }
sphere { 0, 1 pigment { average color_map { [0 rgb 0] [1 rgb 1] } } }
sphere { 0, 1 pigment { average pigment_map { [1 rgb 1] [-1 rgb 0] } } }
sphere { 0, 1 pigment { average pigment_map { [rgb 1] [2 rgb 0] } scale 2 } }
