#version 3.7;
// decl_kinds: #declare and #local of every kind of value: float, vector, colour, pigment,
// finish, texture, interior and object; each used, some with further items that override.
global_settings { assumed_gamma 1.0 }
#declare R = 0.6;
#declare Up = <0, 1, 0>;
#local Spacing = 1.5;
#declare Gold = color rgb <0.9, 0.7, 0.2>;
#declare Sky = rgb <0.3, 0.5, 0.9>;
#declare GoldPig = pigment { color Gold }
#declare Shiny = finish { phong 0.9 phong_size 20 }
#declare Tex = texture { pigment { color rgb <0.8, 0.2, 0.3> } finish { Shiny } }
#declare Glass = interior { ior 1.5 }
#declare Ball = sphere { <0, 0, 0>, R }
camera { location <0, 1, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -5> color rgb <1, 1, 1> }
object { Ball translate -Spacing*1.5*x pigment { GoldPig } }
object { Ball translate -Spacing*0.5*x texture { Tex } }
object { Ball translate Spacing*0.5*x texture { Tex pigment { Sky } } }
object { Ball translate Spacing*1.5*x pigment { GoldPig } finish { Shiny ambient 0.4 } }
box { <-3, 1.2, 1>, <3, 1.8, 1.1> translate Up*0.2 pigment { color rgb 1 } }
sphere { <0, 1.3, -0.5>, 0.4 pigment { color rgbf <1, 1, 1, 0.9> } interior { Glass } }
