#version 3.7;
// A blob needs a component; a cylindrical component needs two distinct ends.
blob { threshold 0.5 pigment { color rgb 1 } }
blob { cylinder { <1, 0, 0>, <1, 0, 0>, 1, 1 } }
blob { sphere { 0, 1, 1 rotate y } component 1, 1 }
