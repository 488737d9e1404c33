#version 3.7;
// sky_fog_declared: a declared sky_sphere used as sky_sphere { NAME ... } with a further
// pigment layered on top and a rotate after its own; a declared fog used as fog { NAME ... }
// with its distance and colour changed; both copied by #declare.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 1.2, 0> }
light_source { <-5, 6, -10> color rgb <1, 1, 1> }
#declare Sky = sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.4, 0.1>] [0.5 rgb <0.2, 0.3, 0.8>] [1 rgb <0.05, 0.05, 0.3>] } } rotate x*-10 };
#declare Sky2 = Sky;
#declare Haze = fog { distance 30 color rgbf <0.6, 0.7, 0.9, 0.3> };
#declare Haze2 = Haze;
sky_sphere { Sky2 pigment { bozo color_map { [0.5 rgbt 1] [0.7 rgbt <1, 1, 1, 0.2>] } scale 0.2 } rotate z*15 }
fog { Haze2 distance 12 color rgbt <0.7, 0.72, 0.75, 0.6> }
plane { y, 0 pigment { checker rgb <1, 1, 1> rgb <0.2, 0.4, 0.2> } }
sphere { <-1.5, 1, 3>, 1 pigment { rgb <0.9, 0.1, 0.1> } }
sphere { <2, 1, 12>, 1 pigment { rgb <0.1, 0.1, 0.9> } }
