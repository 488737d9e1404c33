sphere { 0, () }
