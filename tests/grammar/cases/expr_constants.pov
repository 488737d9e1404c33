#declare A = pi;
#declare B = x + y + z;
#declare C = t + u + v;
#declare D = true + false + yes + no + on + off;
