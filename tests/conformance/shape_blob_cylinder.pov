#version 3.7;
// povc-test: width=240 height=180
// Blob cylinders (body and round ends), crossing with a sphere of negative strength between
// them, a slanted one with a non-uniform scale of its own; and a blob in a difference.
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0, 0> }
light_source { <4, 10, -6> color rgb 1 }
light_source { <-6, 5, -3> color rgb 0.35 }
plane { y, -1.5 pigment { color rgb <0.6, 0.6, 0.5> } }
blob {
  threshold 0.5
  cylinder { <-2.2, 0, 0>, <2.2, 0, 0>, 0.9, 2 }
  cylinder { <0, 0, -1.8>, <0, 0, 1.8>, 0.9, 2 }
  sphere { <0, 0.8, 0>, 0.9, -3 }
  cylinder { <-1.5, 0.5, 1.2>, <1.2, 1.8, 1.6>, 0.5, 1.5 scale <1, 1.3, 1> }
  pigment { color rgb <0.9, 0.2, 0.2> }
  finish { phong 0.7 }
  rotate y*20
}
difference {
  blob {
    threshold 0.4
    cylinder { <0, -1, 0>, <0, 1, 0>, 0.7, 1 }
    sphere { <0, 1.2, 0>, 0.8, 1 }
  }
  box { <-1, 0.3, -1>, <0, 3, 0> }
  pigment { color rgb <0.2, 0.8, 0.4> }
  translate <2.6, 0, -1.8>
}
