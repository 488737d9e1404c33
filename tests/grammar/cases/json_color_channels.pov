background { color White filter 0.5 }
light_source { <0, 1, 0> color red 1 blue 0.5 }
