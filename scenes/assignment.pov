#version 3.7;
// assignment.pov: the statements of the assignment text, as written there: its 50 % white
// light, its red sphere with the complete finish, and its glass sphere with interior ior 1.5 and
// a pigment of rgbf<1.0,1.0,1.0,0.5> (given a center here: the text's `sphere{ 1 ...` has none),
// on a tiled floor. Meant for 512x512.
global_settings { assumed_gamma 1.0 ambient_light rgb<0.4, 0.4, 0.4> max_trace_level 8 }

camera { location <0.5, 3.6, -6.5> look_at <0, 0.7, 0> right x up y angle 50 }

light_source { <3, 5, -6> color rgb<0.5, 0.5, 0.5> }
light_source { <-6, 8, -3> color rgb<0.6, 0.6, 0.6> }
light_source { <0, 12, -14> color rgb<0.3, 0.3, 0.3> }

background { color rgb<0.55, 0.7, 0.9> }

sphere { <-1.1, 1, 0.6>, 1
pigment {color rgb<1.0, 0.0, 0.0> }
finish {
ambient 0.2
diffuse 0.7
phong 0.5
phong_size 25
metallic 1
reflection 0.8
}
}

sphere{ <1.2, 1, -0.6>, 1
pigment{ rgbf<1.0,1.0,1.0,0.5> }
interior {ior 1.5}
}

#declare TileLight = texture { pigment { color rgb<0.9, 0.88, 0.8> } finish { diffuse 0.7 } }
#declare TileDark = texture { pigment { color rgb<0.15, 0.2, 0.35> } finish { diffuse 0.7 reflection 0.1 } }
plane { y, 0 texture { TileLight } }
box { <-8, -1, -8>, <-7, 0.001, -7> texture { TileDark } }
box { <-8, -1, -6>, <-7, 0.001, -5> texture { TileDark } }
box { <-8, -1, -4>, <-7, 0.001, -3> texture { TileDark } }
box { <-8, -1, -2>, <-7, 0.001, -1> texture { TileDark } }
box { <-8, -1, 0>, <-7, 0.001, 1> texture { TileDark } }
box { <-8, -1, 2>, <-7, 0.001, 3> texture { TileDark } }
box { <-8, -1, 4>, <-7, 0.001, 5> texture { TileDark } }
box { <-8, -1, 6>, <-7, 0.001, 7> texture { TileDark } }
box { <-7, -1, -7>, <-6, 0.001, -6> texture { TileDark } }
box { <-7, -1, -5>, <-6, 0.001, -4> texture { TileDark } }
box { <-7, -1, -3>, <-6, 0.001, -2> texture { TileDark } }
box { <-7, -1, -1>, <-6, 0.001, 0> texture { TileDark } }
box { <-7, -1, 1>, <-6, 0.001, 2> texture { TileDark } }
box { <-7, -1, 3>, <-6, 0.001, 4> texture { TileDark } }
box { <-7, -1, 5>, <-6, 0.001, 6> texture { TileDark } }
box { <-7, -1, 7>, <-6, 0.001, 8> texture { TileDark } }
box { <-6, -1, -8>, <-5, 0.001, -7> texture { TileDark } }
box { <-6, -1, -6>, <-5, 0.001, -5> texture { TileDark } }
box { <-6, -1, -4>, <-5, 0.001, -3> texture { TileDark } }
box { <-6, -1, -2>, <-5, 0.001, -1> texture { TileDark } }
box { <-6, -1, 0>, <-5, 0.001, 1> texture { TileDark } }
box { <-6, -1, 2>, <-5, 0.001, 3> texture { TileDark } }
box { <-6, -1, 4>, <-5, 0.001, 5> texture { TileDark } }
box { <-6, -1, 6>, <-5, 0.001, 7> texture { TileDark } }
box { <-5, -1, -7>, <-4, 0.001, -6> texture { TileDark } }
box { <-5, -1, -5>, <-4, 0.001, -4> texture { TileDark } }
box { <-5, -1, -3>, <-4, 0.001, -2> texture { TileDark } }
box { <-5, -1, -1>, <-4, 0.001, 0> texture { TileDark } }
box { <-5, -1, 1>, <-4, 0.001, 2> texture { TileDark } }
box { <-5, -1, 3>, <-4, 0.001, 4> texture { TileDark } }
box { <-5, -1, 5>, <-4, 0.001, 6> texture { TileDark } }
box { <-5, -1, 7>, <-4, 0.001, 8> texture { TileDark } }
box { <-4, -1, -8>, <-3, 0.001, -7> texture { TileDark } }
box { <-4, -1, -6>, <-3, 0.001, -5> texture { TileDark } }
box { <-4, -1, -4>, <-3, 0.001, -3> texture { TileDark } }
box { <-4, -1, -2>, <-3, 0.001, -1> texture { TileDark } }
box { <-4, -1, 0>, <-3, 0.001, 1> texture { TileDark } }
box { <-4, -1, 2>, <-3, 0.001, 3> texture { TileDark } }
box { <-4, -1, 4>, <-3, 0.001, 5> texture { TileDark } }
box { <-4, -1, 6>, <-3, 0.001, 7> texture { TileDark } }
box { <-3, -1, -7>, <-2, 0.001, -6> texture { TileDark } }
box { <-3, -1, -5>, <-2, 0.001, -4> texture { TileDark } }
box { <-3, -1, -3>, <-2, 0.001, -2> texture { TileDark } }
box { <-3, -1, -1>, <-2, 0.001, 0> texture { TileDark } }
box { <-3, -1, 1>, <-2, 0.001, 2> texture { TileDark } }
box { <-3, -1, 3>, <-2, 0.001, 4> texture { TileDark } }
box { <-3, -1, 5>, <-2, 0.001, 6> texture { TileDark } }
box { <-3, -1, 7>, <-2, 0.001, 8> texture { TileDark } }
box { <-2, -1, -8>, <-1, 0.001, -7> texture { TileDark } }
box { <-2, -1, -6>, <-1, 0.001, -5> texture { TileDark } }
box { <-2, -1, -4>, <-1, 0.001, -3> texture { TileDark } }
box { <-2, -1, -2>, <-1, 0.001, -1> texture { TileDark } }
box { <-2, -1, 0>, <-1, 0.001, 1> texture { TileDark } }
box { <-2, -1, 2>, <-1, 0.001, 3> texture { TileDark } }
box { <-2, -1, 4>, <-1, 0.001, 5> texture { TileDark } }
box { <-2, -1, 6>, <-1, 0.001, 7> texture { TileDark } }
box { <-1, -1, -7>, <0, 0.001, -6> texture { TileDark } }
box { <-1, -1, -5>, <0, 0.001, -4> texture { TileDark } }
box { <-1, -1, -3>, <0, 0.001, -2> texture { TileDark } }
box { <-1, -1, -1>, <0, 0.001, 0> texture { TileDark } }
box { <-1, -1, 1>, <0, 0.001, 2> texture { TileDark } }
box { <-1, -1, 3>, <0, 0.001, 4> texture { TileDark } }
box { <-1, -1, 5>, <0, 0.001, 6> texture { TileDark } }
box { <-1, -1, 7>, <0, 0.001, 8> texture { TileDark } }
box { <0, -1, -8>, <1, 0.001, -7> texture { TileDark } }
box { <0, -1, -6>, <1, 0.001, -5> texture { TileDark } }
box { <0, -1, -4>, <1, 0.001, -3> texture { TileDark } }
box { <0, -1, -2>, <1, 0.001, -1> texture { TileDark } }
box { <0, -1, 0>, <1, 0.001, 1> texture { TileDark } }
box { <0, -1, 2>, <1, 0.001, 3> texture { TileDark } }
box { <0, -1, 4>, <1, 0.001, 5> texture { TileDark } }
box { <0, -1, 6>, <1, 0.001, 7> texture { TileDark } }
box { <1, -1, -7>, <2, 0.001, -6> texture { TileDark } }
box { <1, -1, -5>, <2, 0.001, -4> texture { TileDark } }
box { <1, -1, -3>, <2, 0.001, -2> texture { TileDark } }
box { <1, -1, -1>, <2, 0.001, 0> texture { TileDark } }
box { <1, -1, 1>, <2, 0.001, 2> texture { TileDark } }
box { <1, -1, 3>, <2, 0.001, 4> texture { TileDark } }
box { <1, -1, 5>, <2, 0.001, 6> texture { TileDark } }
box { <1, -1, 7>, <2, 0.001, 8> texture { TileDark } }
box { <2, -1, -8>, <3, 0.001, -7> texture { TileDark } }
box { <2, -1, -6>, <3, 0.001, -5> texture { TileDark } }
box { <2, -1, -4>, <3, 0.001, -3> texture { TileDark } }
box { <2, -1, -2>, <3, 0.001, -1> texture { TileDark } }
box { <2, -1, 0>, <3, 0.001, 1> texture { TileDark } }
box { <2, -1, 2>, <3, 0.001, 3> texture { TileDark } }
box { <2, -1, 4>, <3, 0.001, 5> texture { TileDark } }
box { <2, -1, 6>, <3, 0.001, 7> texture { TileDark } }
box { <3, -1, -7>, <4, 0.001, -6> texture { TileDark } }
box { <3, -1, -5>, <4, 0.001, -4> texture { TileDark } }
box { <3, -1, -3>, <4, 0.001, -2> texture { TileDark } }
box { <3, -1, -1>, <4, 0.001, 0> texture { TileDark } }
box { <3, -1, 1>, <4, 0.001, 2> texture { TileDark } }
box { <3, -1, 3>, <4, 0.001, 4> texture { TileDark } }
box { <3, -1, 5>, <4, 0.001, 6> texture { TileDark } }
box { <3, -1, 7>, <4, 0.001, 8> texture { TileDark } }
box { <4, -1, -8>, <5, 0.001, -7> texture { TileDark } }
box { <4, -1, -6>, <5, 0.001, -5> texture { TileDark } }
box { <4, -1, -4>, <5, 0.001, -3> texture { TileDark } }
box { <4, -1, -2>, <5, 0.001, -1> texture { TileDark } }
box { <4, -1, 0>, <5, 0.001, 1> texture { TileDark } }
box { <4, -1, 2>, <5, 0.001, 3> texture { TileDark } }
box { <4, -1, 4>, <5, 0.001, 5> texture { TileDark } }
box { <4, -1, 6>, <5, 0.001, 7> texture { TileDark } }
box { <5, -1, -7>, <6, 0.001, -6> texture { TileDark } }
box { <5, -1, -5>, <6, 0.001, -4> texture { TileDark } }
box { <5, -1, -3>, <6, 0.001, -2> texture { TileDark } }
box { <5, -1, -1>, <6, 0.001, 0> texture { TileDark } }
box { <5, -1, 1>, <6, 0.001, 2> texture { TileDark } }
box { <5, -1, 3>, <6, 0.001, 4> texture { TileDark } }
box { <5, -1, 5>, <6, 0.001, 6> texture { TileDark } }
box { <5, -1, 7>, <6, 0.001, 8> texture { TileDark } }
box { <6, -1, -8>, <7, 0.001, -7> texture { TileDark } }
box { <6, -1, -6>, <7, 0.001, -5> texture { TileDark } }
box { <6, -1, -4>, <7, 0.001, -3> texture { TileDark } }
box { <6, -1, -2>, <7, 0.001, -1> texture { TileDark } }
box { <6, -1, 0>, <7, 0.001, 1> texture { TileDark } }
box { <6, -1, 2>, <7, 0.001, 3> texture { TileDark } }
box { <6, -1, 4>, <7, 0.001, 5> texture { TileDark } }
box { <6, -1, 6>, <7, 0.001, 7> texture { TileDark } }
box { <7, -1, -7>, <8, 0.001, -6> texture { TileDark } }
box { <7, -1, -5>, <8, 0.001, -4> texture { TileDark } }
box { <7, -1, -3>, <8, 0.001, -2> texture { TileDark } }
box { <7, -1, -1>, <8, 0.001, 0> texture { TileDark } }
box { <7, -1, 1>, <8, 0.001, 2> texture { TileDark } }
box { <7, -1, 3>, <8, 0.001, 4> texture { TileDark } }
box { <7, -1, 5>, <8, 0.001, 6> texture { TileDark } }
box { <7, -1, 7>, <8, 0.001, 8> texture { TileDark } }
plane { z, 7 pigment { color rgb<0.7, 0.78, 0.9> } }
