sphere { 0, sqr(2) }
