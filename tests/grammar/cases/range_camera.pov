// A camera vector past what a double can square is an error at the vector.
camera { location <1e308, 0, 0> look_at 0 }
sphere { 0, 1 }
