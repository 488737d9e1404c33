#version 3.7;
global_settings { assumed_gamma 1 }
#include "inc/bad_radius.inc"
