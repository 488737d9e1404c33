#version 3.7;
// glass.pov: glass balls of ior 1.0 (no bending), 1.33 (water), 1.5 (glass) and 2.4 (diamond),
// left to right, a glass box and a tinted glass cylinder, over a tiled floor in front of a striped
// wall. The transparent objects stand 0.002 above the floor: a face that coincides with the
// floor would make the picture depend on rounding. Meant for 512x512.
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0, 3.2, -7.5> look_at <0, 0.8, 0> right x up y angle 50 }
light_source { <-5, 9, -7> color rgb <1, 1, 1> }
light_source { <6, 6, -4> color rgb <0.35, 0.35, 0.4> }
background { color rgb <0.1, 0.1, 0.15> }

#declare Glass = finish { ambient 0 diffuse 0 phong 0.9 phong_size 120 reflection 0.05 }
#declare Clear = pigment { color rgbf <1, 1, 1, 0.95> }

sphere { <-2.7, 0.7, -1.2>, 0.7 pigment { Clear } finish { Glass } interior { ior 1.0 } }
sphere { <-0.9, 0.7, -1.2>, 0.7 pigment { Clear } finish { Glass } interior { ior 1.33 } }
sphere { <0.9, 0.7, -1.2>, 0.7 pigment { Clear } finish { Glass } interior { ior 1.5 } }
sphere { <2.7, 0.7, -1.2>, 0.7 pigment { Clear } finish { Glass } interior { ior 2.4 } }

box { <-0.6, 0.002, -0.6>, <0.6, 1.2, 0.6> rotate y*35 translate <-1.8, 0, 1.3>
  pigment { color rgbf <0.85, 0.95, 1, 0.9> } finish { Glass } interior { ior 1.5 } }
cylinder { <0, 0.002, 0>, <0, 1.4, 0>, 0.5 translate <1.8, 0, 1.3>
  pigment { color rgbf <1, 0.75, 0.4, 0.9> } finish { Glass } interior { ior 1.5 } }

#declare TileLight = texture { pigment { color rgb <0.92, 0.92, 0.88> } }
#declare TileDark = texture { pigment { color rgb <0.2, 0.22, 0.3> } }
plane { y, 0 texture { TileLight } }
box { <-6, -1, -6>, <-5.25, 0.001, -5.25> texture { TileDark } }
box { <-6, -1, -4.5>, <-5.25, 0.001, -3.75> texture { TileDark } }
box { <-6, -1, -3>, <-5.25, 0.001, -2.25> texture { TileDark } }
box { <-6, -1, -1.5>, <-5.25, 0.001, -0.75> texture { TileDark } }
box { <-6, -1, 0>, <-5.25, 0.001, 0.75> texture { TileDark } }
box { <-6, -1, 1.5>, <-5.25, 0.001, 2.25> texture { TileDark } }
box { <-6, -1, 3>, <-5.25, 0.001, 3.75> texture { TileDark } }
box { <-6, -1, 4.5>, <-5.25, 0.001, 5.25> texture { TileDark } }
box { <-5.25, -1, -5.25>, <-4.5, 0.001, -4.5> texture { TileDark } }
box { <-5.25, -1, -3.75>, <-4.5, 0.001, -3> texture { TileDark } }
box { <-5.25, -1, -2.25>, <-4.5, 0.001, -1.5> texture { TileDark } }
box { <-5.25, -1, -0.75>, <-4.5, 0.001, 0> texture { TileDark } }
box { <-5.25, -1, 0.75>, <-4.5, 0.001, 1.5> texture { TileDark } }
box { <-5.25, -1, 2.25>, <-4.5, 0.001, 3> texture { TileDark } }
box { <-5.25, -1, 3.75>, <-4.5, 0.001, 4.5> texture { TileDark } }
box { <-5.25, -1, 5.25>, <-4.5, 0.001, 6> texture { TileDark } }
box { <-4.5, -1, -6>, <-3.75, 0.001, -5.25> texture { TileDark } }
box { <-4.5, -1, -4.5>, <-3.75, 0.001, -3.75> texture { TileDark } }
box { <-4.5, -1, -3>, <-3.75, 0.001, -2.25> texture { TileDark } }
box { <-4.5, -1, -1.5>, <-3.75, 0.001, -0.75> texture { TileDark } }
box { <-4.5, -1, 0>, <-3.75, 0.001, 0.75> texture { TileDark } }
box { <-4.5, -1, 1.5>, <-3.75, 0.001, 2.25> texture { TileDark } }
box { <-4.5, -1, 3>, <-3.75, 0.001, 3.75> texture { TileDark } }
box { <-4.5, -1, 4.5>, <-3.75, 0.001, 5.25> texture { TileDark } }
box { <-3.75, -1, -5.25>, <-3, 0.001, -4.5> texture { TileDark } }
box { <-3.75, -1, -3.75>, <-3, 0.001, -3> texture { TileDark } }
box { <-3.75, -1, -2.25>, <-3, 0.001, -1.5> texture { TileDark } }
box { <-3.75, -1, -0.75>, <-3, 0.001, 0> texture { TileDark } }
box { <-3.75, -1, 0.75>, <-3, 0.001, 1.5> texture { TileDark } }
box { <-3.75, -1, 2.25>, <-3, 0.001, 3> texture { TileDark } }
box { <-3.75, -1, 3.75>, <-3, 0.001, 4.5> texture { TileDark } }
box { <-3.75, -1, 5.25>, <-3, 0.001, 6> texture { TileDark } }
box { <-3, -1, -6>, <-2.25, 0.001, -5.25> texture { TileDark } }
box { <-3, -1, -4.5>, <-2.25, 0.001, -3.75> texture { TileDark } }
box { <-3, -1, -3>, <-2.25, 0.001, -2.25> texture { TileDark } }
box { <-3, -1, -1.5>, <-2.25, 0.001, -0.75> texture { TileDark } }
box { <-3, -1, 0>, <-2.25, 0.001, 0.75> texture { TileDark } }
box { <-3, -1, 1.5>, <-2.25, 0.001, 2.25> texture { TileDark } }
box { <-3, -1, 3>, <-2.25, 0.001, 3.75> texture { TileDark } }
box { <-3, -1, 4.5>, <-2.25, 0.001, 5.25> texture { TileDark } }
box { <-2.25, -1, -5.25>, <-1.5, 0.001, -4.5> texture { TileDark } }
box { <-2.25, -1, -3.75>, <-1.5, 0.001, -3> texture { TileDark } }
box { <-2.25, -1, -2.25>, <-1.5, 0.001, -1.5> texture { TileDark } }
box { <-2.25, -1, -0.75>, <-1.5, 0.001, 0> texture { TileDark } }
box { <-2.25, -1, 0.75>, <-1.5, 0.001, 1.5> texture { TileDark } }
box { <-2.25, -1, 2.25>, <-1.5, 0.001, 3> texture { TileDark } }
box { <-2.25, -1, 3.75>, <-1.5, 0.001, 4.5> texture { TileDark } }
box { <-2.25, -1, 5.25>, <-1.5, 0.001, 6> texture { TileDark } }
box { <-1.5, -1, -6>, <-0.75, 0.001, -5.25> texture { TileDark } }
box { <-1.5, -1, -4.5>, <-0.75, 0.001, -3.75> texture { TileDark } }
box { <-1.5, -1, -3>, <-0.75, 0.001, -2.25> texture { TileDark } }
box { <-1.5, -1, -1.5>, <-0.75, 0.001, -0.75> texture { TileDark } }
box { <-1.5, -1, 0>, <-0.75, 0.001, 0.75> texture { TileDark } }
box { <-1.5, -1, 1.5>, <-0.75, 0.001, 2.25> texture { TileDark } }
box { <-1.5, -1, 3>, <-0.75, 0.001, 3.75> texture { TileDark } }
box { <-1.5, -1, 4.5>, <-0.75, 0.001, 5.25> texture { TileDark } }
box { <-0.75, -1, -5.25>, <0, 0.001, -4.5> texture { TileDark } }
box { <-0.75, -1, -3.75>, <0, 0.001, -3> texture { TileDark } }
box { <-0.75, -1, -2.25>, <0, 0.001, -1.5> texture { TileDark } }
box { <-0.75, -1, -0.75>, <0, 0.001, 0> texture { TileDark } }
box { <-0.75, -1, 0.75>, <0, 0.001, 1.5> texture { TileDark } }
box { <-0.75, -1, 2.25>, <0, 0.001, 3> texture { TileDark } }
box { <-0.75, -1, 3.75>, <0, 0.001, 4.5> texture { TileDark } }
box { <-0.75, -1, 5.25>, <0, 0.001, 6> texture { TileDark } }
box { <0, -1, -6>, <0.75, 0.001, -5.25> texture { TileDark } }
box { <0, -1, -4.5>, <0.75, 0.001, -3.75> texture { TileDark } }
box { <0, -1, -3>, <0.75, 0.001, -2.25> texture { TileDark } }
box { <0, -1, -1.5>, <0.75, 0.001, -0.75> texture { TileDark } }
box { <0, -1, 0>, <0.75, 0.001, 0.75> texture { TileDark } }
box { <0, -1, 1.5>, <0.75, 0.001, 2.25> texture { TileDark } }
box { <0, -1, 3>, <0.75, 0.001, 3.75> texture { TileDark } }
box { <0, -1, 4.5>, <0.75, 0.001, 5.25> texture { TileDark } }
box { <0.75, -1, -5.25>, <1.5, 0.001, -4.5> texture { TileDark } }
box { <0.75, -1, -3.75>, <1.5, 0.001, -3> texture { TileDark } }
box { <0.75, -1, -2.25>, <1.5, 0.001, -1.5> texture { TileDark } }
box { <0.75, -1, -0.75>, <1.5, 0.001, 0> texture { TileDark } }
box { <0.75, -1, 0.75>, <1.5, 0.001, 1.5> texture { TileDark } }
box { <0.75, -1, 2.25>, <1.5, 0.001, 3> texture { TileDark } }
box { <0.75, -1, 3.75>, <1.5, 0.001, 4.5> texture { TileDark } }
box { <0.75, -1, 5.25>, <1.5, 0.001, 6> texture { TileDark } }
box { <1.5, -1, -6>, <2.25, 0.001, -5.25> texture { TileDark } }
box { <1.5, -1, -4.5>, <2.25, 0.001, -3.75> texture { TileDark } }
box { <1.5, -1, -3>, <2.25, 0.001, -2.25> texture { TileDark } }
box { <1.5, -1, -1.5>, <2.25, 0.001, -0.75> texture { TileDark } }
box { <1.5, -1, 0>, <2.25, 0.001, 0.75> texture { TileDark } }
box { <1.5, -1, 1.5>, <2.25, 0.001, 2.25> texture { TileDark } }
box { <1.5, -1, 3>, <2.25, 0.001, 3.75> texture { TileDark } }
box { <1.5, -1, 4.5>, <2.25, 0.001, 5.25> texture { TileDark } }
box { <2.25, -1, -5.25>, <3, 0.001, -4.5> texture { TileDark } }
box { <2.25, -1, -3.75>, <3, 0.001, -3> texture { TileDark } }
box { <2.25, -1, -2.25>, <3, 0.001, -1.5> texture { TileDark } }
box { <2.25, -1, -0.75>, <3, 0.001, 0> texture { TileDark } }
box { <2.25, -1, 0.75>, <3, 0.001, 1.5> texture { TileDark } }
box { <2.25, -1, 2.25>, <3, 0.001, 3> texture { TileDark } }
box { <2.25, -1, 3.75>, <3, 0.001, 4.5> texture { TileDark } }
box { <2.25, -1, 5.25>, <3, 0.001, 6> texture { TileDark } }
box { <3, -1, -6>, <3.75, 0.001, -5.25> texture { TileDark } }
box { <3, -1, -4.5>, <3.75, 0.001, -3.75> texture { TileDark } }
box { <3, -1, -3>, <3.75, 0.001, -2.25> texture { TileDark } }
box { <3, -1, -1.5>, <3.75, 0.001, -0.75> texture { TileDark } }
box { <3, -1, 0>, <3.75, 0.001, 0.75> texture { TileDark } }
box { <3, -1, 1.5>, <3.75, 0.001, 2.25> texture { TileDark } }
box { <3, -1, 3>, <3.75, 0.001, 3.75> texture { TileDark } }
box { <3, -1, 4.5>, <3.75, 0.001, 5.25> texture { TileDark } }
box { <3.75, -1, -5.25>, <4.5, 0.001, -4.5> texture { TileDark } }
box { <3.75, -1, -3.75>, <4.5, 0.001, -3> texture { TileDark } }
box { <3.75, -1, -2.25>, <4.5, 0.001, -1.5> texture { TileDark } }
box { <3.75, -1, -0.75>, <4.5, 0.001, 0> texture { TileDark } }
box { <3.75, -1, 0.75>, <4.5, 0.001, 1.5> texture { TileDark } }
box { <3.75, -1, 2.25>, <4.5, 0.001, 3> texture { TileDark } }
box { <3.75, -1, 3.75>, <4.5, 0.001, 4.5> texture { TileDark } }
box { <3.75, -1, 5.25>, <4.5, 0.001, 6> texture { TileDark } }
box { <4.5, -1, -6>, <5.25, 0.001, -5.25> texture { TileDark } }
box { <4.5, -1, -4.5>, <5.25, 0.001, -3.75> texture { TileDark } }
box { <4.5, -1, -3>, <5.25, 0.001, -2.25> texture { TileDark } }
box { <4.5, -1, -1.5>, <5.25, 0.001, -0.75> texture { TileDark } }
box { <4.5, -1, 0>, <5.25, 0.001, 0.75> texture { TileDark } }
box { <4.5, -1, 1.5>, <5.25, 0.001, 2.25> texture { TileDark } }
box { <4.5, -1, 3>, <5.25, 0.001, 3.75> texture { TileDark } }
box { <4.5, -1, 4.5>, <5.25, 0.001, 5.25> texture { TileDark } }
box { <5.25, -1, -5.25>, <6, 0.001, -4.5> texture { TileDark } }
box { <5.25, -1, -3.75>, <6, 0.001, -3> texture { TileDark } }
box { <5.25, -1, -2.25>, <6, 0.001, -1.5> texture { TileDark } }
box { <5.25, -1, -0.75>, <6, 0.001, 0> texture { TileDark } }
box { <5.25, -1, 0.75>, <6, 0.001, 1.5> texture { TileDark } }
box { <5.25, -1, 2.25>, <6, 0.001, 3> texture { TileDark } }
box { <5.25, -1, 3.75>, <6, 0.001, 4.5> texture { TileDark } }
box { <5.25, -1, 5.25>, <6, 0.001, 6> texture { TileDark } }

box { <-8, 0, 3>, <-5, 3.5, 3.3> pigment { color rgb <0.9, 0.25, 0.2> } }
box { <-5, 0, 3>, <-2, 3.5, 3.3> pigment { color rgb <0.95, 0.8, 0.2> } }
box { <-2, 0, 3>, <1, 3.5, 3.3> pigment { color rgb <0.25, 0.7, 0.3> } }
box { <1, 0, 3>, <4, 3.5, 3.3> pigment { color rgb <0.2, 0.45, 0.9> } }
box { <4, 0, 3>, <8, 3.5, 3.3> pigment { color rgb <0.6, 0.3, 0.8> } }
