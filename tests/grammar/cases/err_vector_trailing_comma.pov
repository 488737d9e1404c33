// POV-Ray 3.7 passes over a comma before '>' only after 2 to 4 components.
#declare A = <1,>;
#declare B = <1, 2, 3, 4, 5,>;
