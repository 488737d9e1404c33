#local R = 0.5;
#local Pos = <0, R, 0>;
#local Col = colour rgbt <1, 1, 1, 0.5>;
#local Fin = finish { ambient 0 }
#local Thing = cylinder { 0, y, R }
