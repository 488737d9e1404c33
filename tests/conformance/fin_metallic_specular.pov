#version 3.7;
// fin_metallic_specular: specular highlights on copper-coloured balls: plain, metallic 1,
// metallic 0.5; the grazing light at the right shows POV-Ray's Fresnel-like metallic factor.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4.5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb <1, 1, 1> }
light_source { <6, 0, 1> color rgb <0.7, 0.7, 0.7> }
sphere { <-1.8, 0, 0>, 0.85 pigment { color rgb <0.8, 0.35, 0.2> } finish { specular 1 roughness 0.1 } }
sphere { <0, 0, 0>, 0.85 pigment { color rgb <0.8, 0.35, 0.2> } finish { specular 1 roughness 0.1 metallic 1 } }
sphere { <1.8, 0, 0>, 0.85 pigment { color rgb <0.8, 0.35, 0.2> } finish { specular 1 roughness 0.1 metallic 0.5 } }
