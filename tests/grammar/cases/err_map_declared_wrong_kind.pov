#declare M = color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }
#declare P = pigment_map { [0 rgb 1] [1 checker] }
#declare F = 0.5;
plane { z, 1 pigment { gradient x pigment_map { M } } }
plane { z, 2 pigment { gradient x color_map { P } } }
plane { z, 3 pigment { gradient x color_map { F } } }
plane { z, 4 pigment { gradient x color_map { Undeclared } } }
