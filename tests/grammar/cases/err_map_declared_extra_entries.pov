#declare M = color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }
plane { z, 1 pigment { gradient x color_map { M [0.5 rgb 1] } } }
