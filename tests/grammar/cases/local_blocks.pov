#local P = pigment { rgbt <1, 1, 1, 0.5> }
#local T = texture { finish { diffuse 0.9 } pigment { P } }
#local I = interior { ior 1.33 }
