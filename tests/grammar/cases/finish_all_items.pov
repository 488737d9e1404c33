sphere { 0, 1
  finish {
    ambient 0.1 diffuse 0.6 brilliance 1.5
    phong 0.4 phong_size 40 specular 0.2 roughness 0.05
    metallic 0.7 reflection 0.25
  }
}
