#version 3.7;
// povc-test: width=240 height=180
// superellipsoids: a rounded box <0.2, 0.2>, a pillow <1, 0.3>, the octahedron <2, 2>, a star
// <3, 3> and a glass one <0.5, 0.8> refracting the floor; one cut by a sphere.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0, 0> }
light_source { <5, 10, -5> color rgb 1 }
light_source { <-6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.3 } }
superellipsoid { <0.2, 0.2> pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.5 } rotate <0, 30, 0> translate <-2.5, 0, 1> }
superellipsoid { <1, 0.3> pigment { color rgb <0.4, 0.9, 0.4> } finish { phong 0.5 } rotate <-30, 0, 0> translate <0, 0, 1.5> }
superellipsoid { <2, 2> pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.5 } rotate <0, 20, 0> translate <2.5, 0, 1> }
superellipsoid { <3, 3> pigment { color rgb <1, 0.9, 0.3> } scale 1.2 translate <-1.3, 0, -1.5> }
superellipsoid { <0.5, 0.8> pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } translate <1.3, 0, -1.5> }
difference { superellipsoid { <0.3, 0.6> } sphere { <0.7, 0.7, -0.7>, 0.8 } pigment { color rgb <0.9, 0.4, 0.9> } scale 0.6 translate <0, 1.6, 2.5> }
