#declare Orange = <1, 0.5, 0>;
background { <0.1, 0.1, 0.3> }
sphere { 0, 1 pigment { Orange } }
sphere { 0, 1 pigment { color Orange } }
