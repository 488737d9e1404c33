camera { location <0, 1, -3> look_at 0 perspective rotate y*10 }
light_source { <5, 5, -5>, rgb 1 translate x }
