#version 3.7;
// povc-test: width=240 height=180
// Rotated, scaled (not uniformly) and sheared texts, one standing on its edge, one seen from
// behind; the texture given before and after the transforms.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.3, 0> }
light_source { <-3, 8, -6> color rgb 1 }
light_source { <6, 2, -3> color rgb 0.4 }
plane { y, -1 pigment { color rgb 0.7 } }
text { ttf "timrom.ttf" "Rot" 0.5, 0 pigment { color rgb <1, 0.5, 0.2> } scale <1.5, 2, 1> rotate <0, 0, 15> translate <-2.8, -0.5, 1> }
text { ttf "cyrvetic.ttf" "flat" 0.2, 0 rotate <90, 0, 0> scale 1.4 translate <-0.5, -0.8, -1.2> pigment { color rgb <0.3, 0.6, 1> } }
text { ttf "crystal.ttf" "back" 0.4, 0.02 pigment { gradient x color_map { [0 color rgb <1, 1, 0.3>] [1 color rgb <1, 0.3, 0.3>] } } matrix <1, 0, 0, 0.4, 1, 0, 0, 0, 1, 0, 0, 0> rotate <0, 160, 0> translate <2.8, -0.2, 1.5> }
