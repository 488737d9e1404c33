#declare S = sky_sphere { pigment { rgb <0.2, 0.3, 0.8> } }
#declare F = fog { distance 10 color rgb 0.5 }
#declare White = rgb 1;
fog { White distance 5 }
sky_sphere { F }
fog { S distance 3 }
sky_sphere { S pigment { Undeclared } }
fog { F turb_depth }
