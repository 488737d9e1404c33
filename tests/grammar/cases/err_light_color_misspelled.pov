light_source { <0, 10, 0> colr rgb <1, 1, 1> }
