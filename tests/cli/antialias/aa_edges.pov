#version 3.7;
// aa_edges: hard edges for antialiasing (+A0.3 -J, method 1): slanted box edges, a ball's rim
// against the sky, thin cylinders, a reflection and a checker of small boxes, over tile borders.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.6> }
plane { y, 0 pigment { color rgb <1, 0.9, 0.8> } finish { reflection 0.2 } }
sphere { <-1.3, 1, 0>, 1 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1.5, 0.5> rotate 30*y translate <1.4, 0, 0.3> pigment { color rgb <0.3, 0.9, 0.3> } }
#for (I, 0, 6)
  cylinder { <-3 + I, 0, 2>, <-2.6 + I, 2.5, 2>, 0.03 pigment { color rgb 1 } }
#end
#for (I, 0, 5)
  #for (J, 0, 2)
    #if (mod(I + J, 2) = 0)
      box { <-1.5 + 0.5*I, 0, -2 + 0.5*J>, <-1 + 0.5*I, 0.05, -1.5 + 0.5*J> pigment { color rgb 0 } }
    #end
  #end
#end
