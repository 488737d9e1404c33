#version 3.7;
// obj_no_image: a no_image ball is not seen by the camera, nor through a glass ball the camera
// looks through, but casts its shadow and is seen in a mirror (and through the glass in it); a
// no_image CSG union the same.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.3, 0> }
light_source { <-3, 6, -5> color rgb <1, 1, 1> }
plane { y, -1 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.6> } }
box { <-3, -1, 2>, <3, 2.5, 2.2> pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { <-1.2, 0, -0.5>, 0.8 pigment { color rgb <0.9, 0.2, 0.2> } no_image }
union {
  sphere { <1.6, -0.4, -0.8>, 0.5 }
  cylinder { <1.6, -1, -0.8>, <1.6, 1.2, -0.8>, 0.15 }
  pigment { color rgb <0.2, 0.8, 0.2> }
  no_image
}
sphere { <0.3, -0.3, -2.5>, 0.6 pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
         interior { ior 1.0 } }
sphere { <0.3, -0.7, -0.2>, 0.3 pigment { color rgb <0.9, 0.8, 0.2> } no_image }
