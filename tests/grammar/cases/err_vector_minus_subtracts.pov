// POV-Ray reads <1 -2> as <1 - 2>: one component, an error with a help naming the minus.
sphere { <1 -2>, 1 }
