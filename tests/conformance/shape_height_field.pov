#version 3.7;
// povc-test: width=240 height=180
// Height fields from PNG images (data/, made by tools/make-height-images.py), flat triangles:
// an 8-bit grey image scaled and rotated, the same with water_level 0.45 (the part below cut
// away), and a palette image (heights are the indices times 256).
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6.5> look_at <0, 0.4, 0> }
light_source { <-4, 9, -7> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.35 }
plane { y, -0.3 pigment { color rgb <0.35, 0.4, 0.6> } }
height_field {
  png "data/hf_gray8.png"
  pigment { color rgb <0.9, 0.75, 0.5> }
  translate <-0.5, 0, -0.5> scale <4, 1.4, 3> rotate y*15 translate <-1.3, 0, 0.8>
}
height_field {
  png "data/hf_gray8.png" water_level 0.45
  pigment { color rgb <0.5, 0.9, 0.5> }
  translate <-0.5, 0, -0.5> scale <2.5, 1.2, 2> rotate y*-30 translate <2.1, 0, 0.2>
}
height_field {
  png "data/hf_palette.png"
  pigment { color rgb <1, 0.5, 0.5> }
  translate <-0.5, 0, -0.5> scale <2, 1, 1.5> translate <0.6, 0, -2.2>
}
