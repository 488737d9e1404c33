/* an outer comment /* with an inner one */
   whose own end is missing
sphere { 0, 1 }
