// Declared pigment, finish, texture and interior reused, each followed by items that override it.
sphere { 0, 1
  pigment { P_Red }
  finish { F_Shiny reflection 0.3 }
  texture { T_Glass pigment { P_Clear } finish { F_Shiny } }
  interior { I_Water ior 1.4 }
}
