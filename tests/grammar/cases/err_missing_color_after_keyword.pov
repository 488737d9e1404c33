light_source { <0, 10, 0> color }
