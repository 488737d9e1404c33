#declare A = abs(-1) + sqrt(2) + pow(2, 3) + sin(0) + cos(0) + tan(0);
#declare B = asin(1) + acos(1) + atan2(1, 2) + min(1, 2) + max(1, 2, 3);
#declare C = radians(180) + degrees(pi) + floor(1.5) + ceil(1.5);
#declare D = mod(7, 3) + exp(1) + log(10);
#declare E = sqrt (4);
