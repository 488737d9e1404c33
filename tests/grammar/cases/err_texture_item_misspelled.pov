sphere { 0, 1 texture { pigmnt { rgb 1 } } }
