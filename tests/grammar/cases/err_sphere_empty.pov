sphere { }
