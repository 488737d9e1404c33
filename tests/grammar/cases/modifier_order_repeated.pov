// Modifiers in any order, repeated: kept in written order.
sphere { 0, 1
  scale 2 pigment { rgb 1 } translate x pigment { rgb 0 } no_shadow scale 3
}
