#version 3.7;
// directives.pov: a scene made by the directive language: colours and finishes from POV-Ray's
// own include files, a macro that places a ring of spheres, a #for loop of rings climbing a
// helix, rand() from a seeded stream, and a #switch that picks each ring's metal. Meant for
// 512x512.
#include "colors.inc"
#include "finish.inc"
#include "math.inc"
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 7, -12> look_at <0, 1.9, 0> angle 48 }
light_source { <-8, 14, -10> color White }
light_source { <9, 6, -6> color Gray40 }
background { color MidnightBlue * 0.5 }

plane { y, 0 pigment { color Gray35 } finish { reflection 0.35 } }

// Count spheres of radius R, coloured C, on a ring of radius Radius at height Y.
#macro Ring(Count, Radius, Y, R, C, F)
  #local Step = 360 / Count;
  #for (K, 0, Count - 1)
    sphere { <Radius, Y, 0>, R rotate y * (K * Step + Y * 40)
      pigment { color C } finish { F } }
  #end
#end

#declare Stream = seed(2026);
#declare Rings = 6;
#for (I, 0, Rings - 1)
  #local T = I / (Rings - 1);
  #switch (mod(I, 3))
    #case (0) #local C = Scarlet; #break
    #case (1) #local C = Gold; #break
    #else #local C = SkyBlue;
  #end
  Ring(18 - 2 * I, 3.4 - 2.2 * T, 0.35 + 0.75 * I, 0.2 + 0.12 * rand(Stream), C, Phong_Shiny)
#end
sphere { <0, 1.1, 0>, 1.0 pigment { color rgbf <0.9, 0.95, 1, 0.9> } finish { Glossy }
  interior { ior 1.5 } }
