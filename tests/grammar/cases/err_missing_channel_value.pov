background { color red 1 green }
