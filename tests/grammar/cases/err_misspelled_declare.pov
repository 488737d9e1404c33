#delcare R = 1;
