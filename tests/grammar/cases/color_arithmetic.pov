#declare Half = White*0.5;
#declare Dark = rgb 1 - Gray20;
#declare Mix = (Red + Blue)/2;
#declare Pale = color Red*0.5 + rgb <0.5, 0.5, 0.5>;
