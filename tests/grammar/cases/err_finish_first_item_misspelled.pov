// The first word of a finish could be a declared finish's name; a value after it shows it is not.
sphere { 0, 1 finish { ambeint 0.2 } }
