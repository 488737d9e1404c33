sphere { 0, 1 interior { ior 2.4 } interior {} }
