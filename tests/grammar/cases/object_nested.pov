object { object { cylinder { 0, y, 1 open } } rotate 90*x }
