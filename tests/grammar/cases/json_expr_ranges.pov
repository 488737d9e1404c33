#declare M = (1 + 2) * -V.y;
#declare F = max(1, sqrt(4)) / 2;
