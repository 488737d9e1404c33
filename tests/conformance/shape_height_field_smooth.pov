#version 3.7;
// povc-test: width=240 height=180
// Smooth height fields: POV-Ray's vertex normals (16-bit fixed point) blended across each cell,
// on a 16-bit grey PNG dome with fine ripples and on the 8-bit hills under a non-uniform scale
// (POV-Ray normalises the vertex normals in world space before the blend); a flat one beside
// for comparison.
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -6> look_at <0, 0.2, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 3, -2> color rgb 0.3 }
plane { y, -0.5 pigment { color rgb <0.5, 0.45, 0.4> } }
height_field {
  png "data/hf_gray16.png" smooth
  pigment { color rgb <0.6, 0.8, 1> }
  finish { phong 0.6 }
  translate <-0.5, 0, -0.5> scale 2.6 translate <-1.5, -0.4, 0.6>
}
height_field {
  png "data/hf_gray8.png" smooth
  pigment { color rgb <1, 0.8, 0.5> }
  finish { phong 0.4 }
  translate <-0.5, 0, -0.5> scale <2.4, 0.8, 2> rotate y*20 translate <1.5, -0.5, 0.8>
}
height_field {
  png "data/hf_gray8.png"
  pigment { color rgb <1, 0.8, 0.5> }
  translate <-0.5, 0, -0.5> scale 1.6 rotate y*-10 translate <0.2, -0.5, -2>
}
