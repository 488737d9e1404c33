#declare F = 2.5;
#declare V = <1, 2, 3>;
#declare C = rgb <1, 0, 0>;
#declare K = color red 1;
#declare N = F;
