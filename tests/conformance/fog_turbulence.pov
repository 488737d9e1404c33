#version 3.7;
// fog_turbulence: fog turbulence with POV-Ray's meaning: a constant fog with turbulence,
// octaves, omega, lambda and turb_depth, and a ground fog with turbulence alone (turb_depth 0.5,
// octaves 6); the fog thins where the turbulence is high, the more the nearer.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 1, 0> }
light_source { <-5, 8, -10> color rgb <1, 1, 1> }
background { rgb <0.1, 0.15, 0.3> }
fog { fog_type 1 distance 9 color rgb <0.8, 0.8, 0.85> turbulence <0.8, 0.4, 0.6> octaves 4 omega 0.7 lambda 2.3 turb_depth 0.9 }
fog { fog_type 2 distance 3 fog_offset 0.3 fog_alt 0.6 color rgb <0.9, 0.6, 0.4> turbulence 1.2 }
plane { y, 0 pigment { checker rgb <1, 1, 1> rgb <0.15, 0.3, 0.15> } }
sphere { <-2, 1, 2>, 1 pigment { rgb <0.9, 0.1, 0.1> } }
sphere { <1.5, 1.2, 6>, 1.2 pigment { rgb <0.1, 0.2, 0.9> } }
box { <-6, 0, 14>, <6, 4, 15> pigment { rgb <0.9, 0.9, 0.2> } }
