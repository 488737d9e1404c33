#version 3.7;
// mesh_inside: a closed mesh2 cube with an inside_vector is solid: CSG cuts it (intersection with
// a sphere, a difference), and a glass one refracts through its interior.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-4, 8, -7> color rgb 1 }
plane { y, -0.01 pigment { checker color rgb 0.8 color rgb 0.3 } }
#declare Cube = mesh2 {
  vertex_vectors { 8, <-1,-1,-1>, <1,-1,-1>, <1,1,-1>, <-1,1,-1>, <-1,-1,1>, <1,-1,1>, <1,1,1>, <-1,1,1> }
  face_indices { 12, <0,1,2>, <0,2,3>, <4,6,5>, <4,7,6>, <0,4,5>, <0,5,1>, <3,2,6>, <3,6,7>,
    <0,3,7>, <0,7,4>, <1,5,6>, <1,6,2> }
  inside_vector <0.3, 1, 0.2>
};
intersection { object { Cube } sphere { 0, 1.3 } pigment { color rgb <0.9, 0.5, 0.3> }
  scale 0.6 rotate <20, 30, 0> translate <-1.5, 0.7, 0> }
difference { object { Cube } cylinder { <0, 0, -2>, <0, 0, 2>, 0.6 } pigment { color rgb <0.4, 0.8, 0.4> }
  scale 0.55 rotate y * -25 translate <0, 0.6, 0.6> }
object { Cube pigment { color rgbf <0.9, 1, 0.95, 0.9> } interior { ior 1.5 } finish { phong 0.5 }
  scale 0.5 rotate <10, 40, 0> translate <1.5, 0.6, -0.5> }
