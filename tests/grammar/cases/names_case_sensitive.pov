// Declared names are case sensitive; keywords are lower case.
#declare Red = rgb <1, 0, 0>;
#declare RED = rgb <0.5, 0, 0>;
#declare red_ = 1;
#declare _under = 2;
#declare X = x;
background { Red }
