background { clour rgb 0.5 }
