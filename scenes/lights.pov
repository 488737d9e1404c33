#version 3.7;
// lights.pov: three coloured lights (red, green, blue) over white objects: where the lights
// overlap the floor is white, and every shadow takes the colour of the lights still reaching it.
// A light moved by its own transforms adds a dim white fill; ambient comes from ambient_light.
// Meant for 512x512.
global_settings { assumed_gamma 1.0 ambient_light rgb <0.3, 0.3, 0.3> }

camera { location <0, 6, -7> look_at <0, 0.6, 0> right x up y angle 50 }
light_source { <-3.5, 7, -2> color rgb <0.9, 0.1, 0.1> }
light_source { <0, 7, 3.5> color rgb <0.1, 0.9, 0.1> }
light_source { <3.5, 7, -2> color rgb <0.1, 0.1, 0.9> }
light_source { <0, 0, -8> color rgb <0.15, 0.15, 0.15> rotate x*30 }

#declare White = pigment { color rgb <0.95, 0.95, 0.95> }
sphere { <0, 1, 0>, 1 pigment { White } finish { phong 0.5 phong_size 30 } }
cylinder { <-2.2, 0, 1.8>, <-2.2, 1.4, 1.8>, 0.3 pigment { White } }
cylinder { <2.2, 0, 1.8>, <2.2, 1.4, 1.8>, 0.3 pigment { White } }
box { <-0.3, 0, -0.3>, <0.3, 0.6, 0.3> rotate y*30 translate <-1.9, 0, -1.6> pigment { White } }
cone { <2, 0, -1.6>, 0.35, <2, 0.9, -1.6>, 0 pigment { White } }
plane { y, 0 pigment { White } }
