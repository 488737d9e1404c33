background { color rgbft <1, 0.5, 0.25, 0.1, 0.2> }
