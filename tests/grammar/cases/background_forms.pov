background { color rgb <0.1, 0.2, 0.3> }
background { Sky_Blue }
background { colour red 0.5 }
