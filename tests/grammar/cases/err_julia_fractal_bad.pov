julia_fractal { <0.1, 0.2, 0.3, 0.4> quaternion sin }
julia_fractal { <0.1, 0.2, 0.3, 0.4> slice <1, 0, 0, 0>, 0 }
julia_fractal { <0.1, 0.2, 0.3, 0.4> slice <0, 0, 0, 0>, 0 }
