#version 3.7;
// assignment_statements: the statements of the assignment text as written there: its
// 50 % white light, its red sphere, its complete finish, its glass sphere (given a center here:
// the text's `sphere{ 1 ...` lacks one) and global_settings { ambient_light ... }.
global_settings { assumed_gamma 1.0 ambient_light rgb <0.3, 0.3, 0.3> }
camera { location <0, 1, -5> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb<0.5, 0.5, 0.5> }
light_source { <-4, 4, -3> color rgb<0.5, 0.5, 0.5> }

sphere { <-1.2, 0, 1>, 1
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

sphere{ <1, 0, -0.5>, 1
pigment{ rgbf<1.0,1.0,1.0,0.5> }
interior {ior 1.5}
}

plane { y, -1 pigment { color rgb<0.2, 0.5, 0.2> } finish { } }
box { <-4, -1, 4>, <4, 3, 4.5> pigment { color rgb<0.9, 0.9, 0.6> } }
