light_sorce { <0, 10, 0> color rgb 1 }
