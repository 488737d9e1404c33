// The assignment's point light: a 50% white light at X=3, Y=5, Z=-6.
light_source { <3, 5, -6> color rgb<0.5, 0.5, 0.5> }
