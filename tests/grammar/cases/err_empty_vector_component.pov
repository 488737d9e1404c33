sphere { <1, , 3>, 1 }
