#version 3.7;
// mirrors.pov: a room whose side walls are facing mirrors, so that the room repeats without
// end; a chrome ball, a red-tinted mirror ball and a half-mirror ball stand on its tiled floor.
// Meant for 512x512.
global_settings { assumed_gamma 1.0 max_trace_level 16 }

camera { location <1.2, 1.9, -4.5> look_at <-1.2, 1.0, 1.5> right x up y angle 62 }
light_source { <0, 3.6, -1> color rgb <0.9, 0.88, 0.8> }
light_source { <1.5, 3, -4> color rgb <0.35, 0.35, 0.4> }

#declare Mirror = finish { ambient 0 diffuse 0 reflection 0.9 }
box { <-3.2, 0.3, -6>, <-3, 3, 4> pigment { color rgb 0 } finish { Mirror } }
box { <3, 0.3, -6>, <3.2, 3, 4> pigment { color rgb 0 } finish { Mirror } }
// walls below the mirrors, the back wall with a window-like panel, the ceiling
box { <-3.3, 0, -6>, <-2.95, 0.3, 4> pigment { color rgb <0.45, 0.3, 0.2> } }
box { <2.95, 0, -6>, <3.3, 0.3, 4> pigment { color rgb <0.45, 0.3, 0.2> } }
box { <-3.3, 0, 4>, <3.3, 4, 4.3> pigment { color rgb <0.85, 0.75, 0.55> } }
box { <-1.2, 1, 3.9>, <1.2, 2.6, 4> pigment { color rgb <0.3, 0.5, 0.8> } }
plane { y, 4 pigment { color rgb <0.9, 0.9, 0.85> } }
plane { -z, 7 pigment { color rgb <0.85, 0.75, 0.55> } }

sphere { <-0.9, 0.8, 1.4>, 0.8 pigment { color rgb <0.9, 0.9, 0.9> } finish { ambient 0 diffuse 0.05 phong 1 phong_size 200 reflection 0.9 } }
sphere { <1.2, 0.55, 0.4>, 0.55 pigment { color rgb <0.3, 0, 0> } finish { diffuse 0.3 phong 0.8 phong_size 80 reflection rgb <0.9, 0.3, 0.3> } }
sphere { <0.2, 0.35, -1.2>, 0.35 pigment { color rgb <0.2, 0.4, 0.9> } finish { phong 0.6 phong_size 40 reflection 0.5 } }
cone { <-2, 0, -0.6>, 0.45, <-2, 1.6, -0.6>, 0 pigment { color rgb <0.95, 0.75, 0.2> } finish { phong 0.5 } }
box { <-0.4, 0, -0.4>, <0.4, 0.8, 0.4> rotate y*20 translate <1.9, 0, 2.6> pigment { color rgb <0.3, 0.75, 0.35> } finish { phong 0.4 } }

#declare TileLight = texture { pigment { color rgb <0.85, 0.82, 0.75> } }
#declare TileDark = texture { pigment { color rgb <0.3, 0.15, 0.1> } finish { reflection 0.15 } }
plane { y, 0 texture { TileLight } }
box { <-3.75, -1, -5.25>, <-3, 0.001, -4.5> texture { TileDark } }
box { <-3.75, -1, -3.75>, <-3, 0.001, -3> texture { TileDark } }
box { <-3.75, -1, -2.25>, <-3, 0.001, -1.5> texture { TileDark } }
box { <-3.75, -1, -0.75>, <-3, 0.001, 0> texture { TileDark } }
box { <-3.75, -1, 0.75>, <-3, 0.001, 1.5> texture { TileDark } }
box { <-3.75, -1, 2.25>, <-3, 0.001, 3> texture { TileDark } }
box { <-3.75, -1, 3.75>, <-3, 0.001, 4.5> texture { TileDark } }
box { <-3, -1, -6>, <-2.25, 0.001, -5.25> texture { TileDark } }
box { <-3, -1, -4.5>, <-2.25, 0.001, -3.75> texture { TileDark } }
box { <-3, -1, -3>, <-2.25, 0.001, -2.25> texture { TileDark } }
box { <-3, -1, -1.5>, <-2.25, 0.001, -0.75> texture { TileDark } }
box { <-3, -1, 0>, <-2.25, 0.001, 0.75> texture { TileDark } }
box { <-3, -1, 1.5>, <-2.25, 0.001, 2.25> texture { TileDark } }
box { <-3, -1, 3>, <-2.25, 0.001, 3.75> texture { TileDark } }
box { <-2.25, -1, -5.25>, <-1.5, 0.001, -4.5> texture { TileDark } }
box { <-2.25, -1, -3.75>, <-1.5, 0.001, -3> texture { TileDark } }
box { <-2.25, -1, -2.25>, <-1.5, 0.001, -1.5> texture { TileDark } }
box { <-2.25, -1, -0.75>, <-1.5, 0.001, 0> texture { TileDark } }
box { <-2.25, -1, 0.75>, <-1.5, 0.001, 1.5> texture { TileDark } }
box { <-2.25, -1, 2.25>, <-1.5, 0.001, 3> texture { TileDark } }
box { <-2.25, -1, 3.75>, <-1.5, 0.001, 4.5> texture { TileDark } }
box { <-1.5, -1, -6>, <-0.75, 0.001, -5.25> texture { TileDark } }
box { <-1.5, -1, -4.5>, <-0.75, 0.001, -3.75> texture { TileDark } }
box { <-1.5, -1, -3>, <-0.75, 0.001, -2.25> texture { TileDark } }
box { <-1.5, -1, -1.5>, <-0.75, 0.001, -0.75> texture { TileDark } }
box { <-1.5, -1, 0>, <-0.75, 0.001, 0.75> texture { TileDark } }
box { <-1.5, -1, 1.5>, <-0.75, 0.001, 2.25> texture { TileDark } }
box { <-1.5, -1, 3>, <-0.75, 0.001, 3.75> texture { TileDark } }
box { <-0.75, -1, -5.25>, <0, 0.001, -4.5> texture { TileDark } }
box { <-0.75, -1, -3.75>, <0, 0.001, -3> texture { TileDark } }
box { <-0.75, -1, -2.25>, <0, 0.001, -1.5> texture { TileDark } }
box { <-0.75, -1, -0.75>, <0, 0.001, 0> texture { TileDark } }
box { <-0.75, -1, 0.75>, <0, 0.001, 1.5> texture { TileDark } }
box { <-0.75, -1, 2.25>, <0, 0.001, 3> texture { TileDark } }
box { <-0.75, -1, 3.75>, <0, 0.001, 4.5> texture { TileDark } }
box { <0, -1, -6>, <0.75, 0.001, -5.25> texture { TileDark } }
box { <0, -1, -4.5>, <0.75, 0.001, -3.75> texture { TileDark } }
box { <0, -1, -3>, <0.75, 0.001, -2.25> texture { TileDark } }
box { <0, -1, -1.5>, <0.75, 0.001, -0.75> texture { TileDark } }
box { <0, -1, 0>, <0.75, 0.001, 0.75> texture { TileDark } }
box { <0, -1, 1.5>, <0.75, 0.001, 2.25> texture { TileDark } }
box { <0, -1, 3>, <0.75, 0.001, 3.75> texture { TileDark } }
box { <0.75, -1, -5.25>, <1.5, 0.001, -4.5> texture { TileDark } }
box { <0.75, -1, -3.75>, <1.5, 0.001, -3> texture { TileDark } }
box { <0.75, -1, -2.25>, <1.5, 0.001, -1.5> texture { TileDark } }
box { <0.75, -1, -0.75>, <1.5, 0.001, 0> texture { TileDark } }
box { <0.75, -1, 0.75>, <1.5, 0.001, 1.5> texture { TileDark } }
box { <0.75, -1, 2.25>, <1.5, 0.001, 3> texture { TileDark } }
box { <0.75, -1, 3.75>, <1.5, 0.001, 4.5> texture { TileDark } }
box { <1.5, -1, -6>, <2.25, 0.001, -5.25> texture { TileDark } }
box { <1.5, -1, -4.5>, <2.25, 0.001, -3.75> texture { TileDark } }
box { <1.5, -1, -3>, <2.25, 0.001, -2.25> texture { TileDark } }
box { <1.5, -1, -1.5>, <2.25, 0.001, -0.75> texture { TileDark } }
box { <1.5, -1, 0>, <2.25, 0.001, 0.75> texture { TileDark } }
box { <1.5, -1, 1.5>, <2.25, 0.001, 2.25> texture { TileDark } }
box { <1.5, -1, 3>, <2.25, 0.001, 3.75> texture { TileDark } }
box { <2.25, -1, -5.25>, <3, 0.001, -4.5> texture { TileDark } }
box { <2.25, -1, -3.75>, <3, 0.001, -3> texture { TileDark } }
box { <2.25, -1, -2.25>, <3, 0.001, -1.5> texture { TileDark } }
box { <2.25, -1, -0.75>, <3, 0.001, 0> texture { TileDark } }
box { <2.25, -1, 0.75>, <3, 0.001, 1.5> texture { TileDark } }
box { <2.25, -1, 2.25>, <3, 0.001, 3> texture { TileDark } }
box { <2.25, -1, 3.75>, <3, 0.001, 4.5> texture { TileDark } }
box { <3, -1, -6>, <3.75, 0.001, -5.25> texture { TileDark } }
box { <3, -1, -4.5>, <3.75, 0.001, -3.75> texture { TileDark } }
box { <3, -1, -3>, <3.75, 0.001, -2.25> texture { TileDark } }
box { <3, -1, -1.5>, <3.75, 0.001, -0.75> texture { TileDark } }
box { <3, -1, 0>, <3.75, 0.001, 0.75> texture { TileDark } }
box { <3, -1, 1.5>, <3.75, 0.001, 2.25> texture { TileDark } }
box { <3, -1, 3>, <3.75, 0.001, 3.75> texture { TileDark } }
