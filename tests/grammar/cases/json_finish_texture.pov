box { 0, 1
  texture { T_Base finish { F_Base metallic } }
  no_shadow
}
