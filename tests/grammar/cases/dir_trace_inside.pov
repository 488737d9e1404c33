// trace() and inside() against the tracer's shapes. The expected #debug output is POV-Ray 3.7.0.10's
// for this file (the normal is the outward one, not turned to face the ray; a miss gives zeros).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = sphere { <1, 0, 0>, 2 scale <1, 2, 1> rotate 30*z }
#declare B = box { -1, 1 translate <0, 3, 0> }
#declare N = <9, 9, 9>;
#declare P = trace(S, <1, 0, -10>, z, N);
#debug concat("P ", vstr(3, P, ", ", 0, 6), " N ", vstr(3, N, ", ", 0, 6), "\n")
#declare P = trace(S, <1, 0, 0>, <0.3, 1, 0.2>, N);
#debug concat("P ", vstr(3, P, ", ", 0, 6), " N ", vstr(3, N, ", ", 0, 6), "\n")
#declare P = trace(B, <0, 0, 0>, -y, N);
#debug concat("miss P ", vstr(3, P, ", ", 0, 6), " N ", vstr(3, N, ", ", 0, 6), "\n")
#declare P = trace(B, <0, 0, 0>, <0, 7, 0>);
#debug concat("P ", vstr(3, P, ", ", 0, 6), "\n")
#debug concat("inside ", str(inside(S, <1, 0, 0>), 0, 0), str(inside(S, <5, 5, 5>), 0, 0), str(inside(B, <0.5, 3.5, 0>), 0, 0), "\n")
#declare Pl = plane { y, 1 }
#declare P = trace(Pl, <0, 5, 0>, <1, -1, 0>, N);
#debug concat("plane P ", vstr(3, P, ", ", 0, 6), " N ", vstr(3, N, ", ", 0, 6), "\n")
#debug concat("inside plane ", str(inside(Pl, <0, 0, 0>), 0, 0), str(inside(Pl, <0, 2, 0>), 0, 0), "\n")
#declare P = trace(S, <1, 0, 0>, <0, 0, 0>, N);
#debug concat("zero dir P ", vstr(3, P, ", ", 0, 6), " N ", vstr(3, N, ", ", 0, 6), "\n")
sphere { 0, 1 }
