julia_fractal { <0.1, 0.2, 0.3, 0.4> hypercomplex pwr(2, 1) }
