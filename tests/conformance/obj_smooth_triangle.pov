#version 3.7;
// obj_smooth_triangle: an octahedron of smooth triangles whose vertex normals point outwards
// from the centre, so that it shades like a ball (phong highlight shows the interpolation);
// beside it the same octahedron of flat triangles.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> }
light_source { <-4, 5, -6> color rgb <1, 1, 1> }
#declare F = finish { phong 0.7 phong_size 15 }
#declare C = <-1.2, 0, 0>;
smooth_triangle { C + x, x, C + y, y, C - z, -z pigment { color rgb <0.9, 0.5, 0.2> } finish { F } }
smooth_triangle { C - z, -z, C + y, y, C - x, -x pigment { color rgb <0.9, 0.5, 0.2> } finish { F } }
smooth_triangle { C + x, x, C - y, -y, C - z, -z pigment { color rgb <0.9, 0.5, 0.2> } finish { F } }
smooth_triangle { C - z, -z, C - y, -y, C - x, -x pigment { color rgb <0.9, 0.5, 0.2> } finish { F } }
smooth_triangle { C + x, x, C + y, y, C + z, z pigment { color rgb <0.9, 0.5, 0.2> } finish { F } }
smooth_triangle { C - x, -x, C + y, y, C + z, z pigment { color rgb <0.9, 0.5, 0.2> } finish { F } }
#declare D = <1.2, 0, 0>;
triangle { D + x, D + y, D - z pigment { color rgb <0.3, 0.6, 0.9> } finish { F } }
triangle { D - z, D + y, D - x pigment { color rgb <0.3, 0.6, 0.9> } finish { F } }
triangle { D + x, D - y, D - z pigment { color rgb <0.3, 0.6, 0.9> } finish { F } }
triangle { D - z, D - y, D - x pigment { color rgb <0.3, 0.6, 0.9> } finish { F } }
triangle { D + x, D + y, D + z pigment { color rgb <0.3, 0.6, 0.9> } finish { F } }
triangle { D - x, D + y, D + z pigment { color rgb <0.3, 0.6, 0.9> } finish { F } }
