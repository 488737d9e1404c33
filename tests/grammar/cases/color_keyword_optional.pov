// color, colour and no keyword at all, in every colour position.
light_source { <0, 10, 0> color rgb 1 }
light_source { <0, 10, 0> colour rgb 1 }
light_source { <0, 10, 0> rgb 1 }
sphere { 0, 1 pigment { colour <1, 0, 0> } }
sphere { 0, 1 pigment { <1, 0, 0> } }
