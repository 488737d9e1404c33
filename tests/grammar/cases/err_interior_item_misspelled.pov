sphere { 0, 1 interior { ir 1.5 } }
