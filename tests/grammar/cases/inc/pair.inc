// Two spheres, with a #local that ends with this file and a #declare that outlives it.
#local Gap = 3;
#declare Pair_Width = Gap + 1;
sphere { <-Gap / 2, 0, 0>, 1 }
sphere { <Gap / 2, 0, 0>, 1 }
