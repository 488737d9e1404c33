#version 3.7;
// povc-test: width=240 height=180
// csg_patterns: patterned textures on CSG children move with every transform above them (a
// child's own and the union's, a difference's inner faces).
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <5, 10, -5> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.4 } }
union {
  sphere { <-1, 0.6, 0>, 0.6 pigment { gradient y color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } scale 0.3 } }
  box { <0.4, 0, -0.5>, <1.4, 1, 0.5> }
  pigment { checker rgb <1,1,0> rgb <0,0.5,0> scale 0.25 }
  rotate 30*y translate <0, 0.2, 0> scale 1.2
}
difference {
  sphere { 0, 0.5 pigment { marble turbulence 0.5 color_map { [0 rgb 1] [1 rgb <0.2,0.2,0.5>] } } }
  box { <0, 0, -1>, <1, 1, 0> pigment { radial frequency 6 } }
  rotate 45*y translate <0, 0.5, -1.5>
}
