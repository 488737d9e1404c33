// Names that start with a keyword are names: spheres is not sphere.
#declare spheres = 2;
#declare sphere_radius = 0.5;
#declare rgb2 = <1, 0, 0>;
#declare xy = 1;
#declare pig = pigment { rgb2 }
#declare finished = 1;
sphere { <spheres, xy, 0>, sphere_radius pigment { pig } }
