#version 3.7;
// obj_cone_open: open cones (no caps): a funnel seen from above and a slanted one with equal radii.
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -4.5> look_at <0, 0, 0> }
light_source { <-3, 8, -3> color rgb <1, 1, 1> }
cone { <-1, -1, 0>, 0.3, <-1, 1, 0>, 1.1 open pigment { color rgb <0.9, 0.6, 0.3> } }
cone { <1.2, -0.8, -0.5>, 0.5, <1.8, 0.6, 1.2>, 0.5 open pigment { color rgb <0.5, 0.8, 0.5> } }
