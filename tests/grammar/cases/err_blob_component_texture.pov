#version 3.7;
// A component's own texture is a feature povc lacks (POV-Ray blends them by density).
blob { sphere { 0, 1, 1 pigment { color rgb x } } }
