sphere { <0,0,0>, 1
finish {
ambient 0.2
diffuse 0.7
phong 0.5
phong_size 25
metallic 1
reflection 0.8

}
}
