sphere { <0, 0, 0>, 1
  pigment { rgb 1 }
  finsh { phong 0.5 }
}
