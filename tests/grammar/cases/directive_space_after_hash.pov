# declare A = 1;
#   version 3.7;
