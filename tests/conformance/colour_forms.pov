#version 3.7;
// colour_forms: the ways to write a colour: color rgb, colour rgb, color and a bare vector, the
// red/green/blue keywords in any order (unset ones are 0), a declared colour, and rgbf with four
// components, all in pigments, a light and ambient_light.
global_settings { assumed_gamma 1.0 ambient_light colour rgb <1, 0.9, 0.8> }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -6> colour red 0.9 green 0.9 blue 1 }
#declare Teal = colour rgb <0.1, 0.7, 0.6>;
sphere { <-2, 0.8, 0>, 0.6 pigment { color rgb <0.9, 0.2, 0.2> } }
sphere { <0, 0.8, 0>, 0.6 pigment { colour rgb <0.2, 0.9, 0.2> } }
sphere { <2, 0.8, 0>, 0.6 pigment { color <0.2, 0.3, 0.9> } }
sphere { <-2, -0.8, 0>, 0.6 pigment { color blue 0.8 red 0.6 } }
sphere { <0, -0.8, 0>, 0.6 pigment { Teal } }
sphere { <2, -0.8, 0>, 0.6 pigment { rgbf <0.9, 0.9, 0.2, 0.4> } }
