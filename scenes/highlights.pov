#version 3.7;
// highlights.pov: highlights compared. Columns: phong with phong_size 8 and 40, specular with
// roughness 0.08 and 0.01. Rows: a plain gold pigment (white highlights), the same with
// metallic (highlights take the gold colour), a copper pigment with metallic 0.6. Two lights,
// one warm and one cool, give two highlights on each ball. Meant for 512x512.
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.7, -9> look_at <0, 1.65, 0> right x up y angle 42 }
light_source { <-6, 7, -8> color rgb <1, 0.95, 0.85> }
light_source { <7, 2, -6> color rgb <0.35, 0.45, 0.7> }
background { color rgb <0.06, 0.06, 0.08> }

sphere { <-2.4, 2.9, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 phong 0.9 phong_size 8 } }
sphere { <-0.8, 2.9, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 phong 0.9 phong_size 40 } }
sphere { <0.8, 2.9, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.08 } }
sphere { <2.4, 2.9, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.01 } }
sphere { <-2.4, 1.65, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 phong 0.9 phong_size 8 metallic } }
sphere { <-0.8, 1.65, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 phong 0.9 phong_size 40 metallic } }
sphere { <0.8, 1.65, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.08 metallic } }
sphere { <2.4, 1.65, 0>, 0.58 pigment { color rgb <0.85, 0.6, 0.15> } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.01 metallic } }
sphere { <-2.4, 0.4, 0>, 0.58 pigment { color rgb <0.75, 0.3, 0.2> } finish { ambient 0.05 diffuse 0.5 phong 0.9 phong_size 8 metallic 0.6 } }
sphere { <-0.8, 0.4, 0>, 0.58 pigment { color rgb <0.75, 0.3, 0.2> } finish { ambient 0.05 diffuse 0.5 phong 0.9 phong_size 40 metallic 0.6 } }
sphere { <0.8, 0.4, 0>, 0.58 pigment { color rgb <0.75, 0.3, 0.2> } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.08 metallic 0.6 } }
sphere { <2.4, 0.4, 0>, 0.58 pigment { color rgb <0.75, 0.3, 0.2> } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.01 metallic 0.6 } }

plane { y, 0 pigment { color rgb <0.25, 0.25, 0.28> } finish { diffuse 0.5 reflection 0.25 } }
box { <-6, 0, 1.5>, <6, 5, 1.6> pigment { color rgb <0.3, 0.3, 0.33> } }
