light_source { color rgb 1 }
