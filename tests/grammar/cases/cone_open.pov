cone { <0, 0, 0>, 1, <0, 2, 0>, 0 open pigment { rgb 1 } }
