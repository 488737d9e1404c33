#declare A = color red 1 green 0.5 blue 0.25 filter 0.1 transmit 0.2;
#declare B = color transmit 0.3 blue 1;
#declare C = green 1;
#declare D = colour filter 0.5 red 0.2 red 0.4;
