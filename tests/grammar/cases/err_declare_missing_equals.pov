#declare R 1;
