#version 3.7;
// normal_transforms: normals moved by their own non-uniform scale and rotation and by the
// object's; no_bump_scale on a turbulent wood slope; granite on a reflecting floor.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-5, 8, -6> color rgb 1 }
sphere { 0, 1
  pigment { rgb <0.9, 0.5, 0.2> }
  normal { bumps 1 scale <0.1, 0.4, 0.2> rotate z*30 }
  finish { specular 0.5 }
  scale <1, 0.6, 1> rotate y*20 translate <-0.9, 1, 0>
}
sphere { 0, 1
  pigment { rgb <0.3, 0.5, 0.9> }
  normal { wood 0.6 scale <0.1, 0.4, 0.2> no_bump_scale turbulence 0.3 }
  scale <1.5, 0.7, 1> translate <1.2, 0.8, 0.5>
}
plane { y, 0 pigment { rgb 0.7 } normal { granite 0.3 scale 2 } finish { reflection 0.3 } }
