#declare R = (1 + (2 * 3)
