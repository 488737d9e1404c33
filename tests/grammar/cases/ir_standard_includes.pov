// POV-Ray's standard include files, read unmodified from povray-includes.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "colors.inc"
#include "textures.inc"
#include "shapes.inc"
#include "metals.inc"
#include "glass.inc"
sphere { 0, 1 pigment { Red } finish { F_MetalA } }
sphere { x, 1 texture { T_Chrome_1A } }
