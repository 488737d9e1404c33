#version 3.7;
// povc-test: width=240 height=180
// Blob spheres: a threshold, a negative component carving a dent, the old `component` form, a
// sphere component scaled non-uniformly (an ellipsoid) and one moved by its own transforms.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.3, 0> }
light_source { <5, 10, -6> color rgb 1 }
light_source { <-6, 4, -4> color rgb 0.4 }
plane { y, -1.2 pigment { color rgb <0.5, 0.5, 0.6> } }
blob {
  threshold 0.6
  sphere { <-0.6, 0, 0>, 1.2, 1 }
  sphere { <0.6, 0, 0>, 1.2, strength 1 }
  sphere { <0, 0.7, -0.6>, 0.8, -1.5 }
  component 1, 0.9, <0, 1, 0.4>
  pigment { color rgb <1, 0.5, 0.2> }
  finish { phong 0.8 }
  translate <-1.2, 0, 0.5>
}
blob {
  threshold 0.5
  sphere { <0, 0, 0>, 1, 1 scale <1.8, 0.7, 1> rotate z*30 }
  sphere { <0, 0, 0>, 0.8, 2 translate <0.6, 0.6, 0> scale 1.2 }
  pigment { color rgb <0.3, 0.6, 1> }
  finish { phong 0.6 }
  rotate y*-20
  translate <1.7, 0, 0>
}
