// Float and vector functions. The expected #debug output is POV-Ray 3.7.0.10's for this file.
#version 3.7;
global_settings { assumed_gamma 1 }
#debug concat(str(abs(-2), 0, 1), " ", str(mod(7, 3), 0, 1), " ", str(mod(-7, 3), 0, 1), " ", str(div(7, 2), 0, 1), " ", str(int(-2.5), 0, 1), "\n")
#debug concat(str(floor(-2.5), 0, 1), " ", str(ceil(-2.5), 0, 1), " ", str(pow(2, 10), 0, 0), " ", str(sqrt(2), 0, 6), "\n")
#debug concat(str(log(1000), 0, 3), " ", str(ln(exp(2)), 0, 3), " ", str(degrees(pi), 0, 1), " ", str(radians(180), 0, 5), "\n")
#debug concat(str(min(3, 1, 2), 0, 0), " ", str(max(3, 1, 2), 0, 0), " ", str(select(-1, 10, 20), 0, 0), " ", str(select(0, 10, 20, 30), 0, 0), "\n")
#debug concat(str(bitwise_and(12, 10), 0, 0), " ", str(bitwise_or(12, 10), 0, 0), " ", str(bitwise_xor(12, 10), 0, 0), "\n")
#debug concat(str(atan2(1, 1), 0, 5), " ", str(vlength(<3, 4, 0>), 0, 1), " ", str(vdot(x, y), 0, 1), "\n")
#debug concat(vstr(3, vcross(x, y), ",", 0, 1), " ", vstr(3, vnormalize(<0, 3, 4>), ",", 0, 2), "\n")
#debug concat(vstr(3, vrotate(x, <0, 0, 90>), ",", 0, 3), " ", vstr(3, vaxis_rotate(x, y, 90), ",", 0, 3), "\n")
#debug concat(str((1 < 2 ? 10 : 20), 0, 0), " ", str((!0) + (!1), 0, 0), " ", str(<1, 2, 3>.y, 0, 0), "\n")
