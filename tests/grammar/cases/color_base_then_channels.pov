#declare Glass = color White filter 0.9;
#declare Tint = color rgb <1, 0.9, 0.8> transmit 0.5 red 0.7;
