// Values past what a double can square (about 1.3e154) are held or left out at lowering, each
// with a warning in place; POV-Ray 3.7 caps max_trace_level at 256 as povc does.
global_settings { max_trace_level 100000 adc_bailout -1 }
camera { location <0, 0, -5> look_at 0 }
light_source { <1e300, 0, 0> color rgb 1 }
light_source { <5, 5, -5> color rgb 1 }
sphere { 0, 1e300 }
sphere { 0, 1 translate 1e300 }
sphere { 0, 1 scale 1e-320 }
sphere { 0, 1 pigment { rgbf <1, 1, 1, 1e300> } }
sphere { 0, 1 pigment { rgbf 1 } interior { ior 1e200 } }
sphere { 0, 1 finish { brilliance -1e308 } }
box { -1, 1 }
