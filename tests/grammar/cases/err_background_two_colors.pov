background { rgb 1 rgb 0 }
