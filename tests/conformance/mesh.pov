#version 3.7;
// mesh: a mesh of flat and smooth triangles (a rippled sheet, rotated) and a mesh2 with
// normal_vectors used through its face indices, both against POV-Ray's single-precision meshes.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-4, 8, -7> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.4 } }
#declare N = 12;
mesh {
  #for (i, 0, N - 1)
    #for (j, 0, N - 1)
      #local A = <i / N * 2 - 1, 0.5 + 0.3 * sin(i * 0.7) * cos(j * 0.5), j / N * 2 - 1>;
      #local B = <(i + 1) / N * 2 - 1, 0.5 + 0.3 * sin((i + 1) * 0.7) * cos(j * 0.5), j / N * 2 - 1>;
      #local C = <i / N * 2 - 1, 0.5 + 0.3 * sin(i * 0.7) * cos((j + 1) * 0.5), (j + 1) / N * 2 - 1>;
      #local D = <(i + 1) / N * 2 - 1, 0.5 + 0.3 * sin((i + 1) * 0.7) * cos((j + 1) * 0.5), (j + 1) / N * 2 - 1>;
      triangle { A, B, C }
      smooth_triangle { B, <0, 1, 0.2>, D, <0.1, 1, 0>, C, <0, 1, -0.1> }
    #end
  #end
  pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.6 }
  rotate y * 20 translate x * -0.6
}
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <0,0,1> }
  normal_vectors { 4, <-1,-1,-1>, <1,0,0>, <0,1,0>, <0,0,1> }
  face_indices { 4, <0,1,2>, <0,1,3>, <0,2,3>, <1,2,3> }
  inside_vector y
  pigment { color rgb <0.3, 0.5, 0.9> }
  scale 0.9 rotate y * -30 translate <1.4, 0.1, -0.5>
}
