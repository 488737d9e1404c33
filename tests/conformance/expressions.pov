#version 3.7;
// expressions: float arithmetic and functions, pi, vectors with x y z, promotion of a float
// to a vector, per-component vector operations and colour arithmetic. Every ball lands on
// a regular 3 x 2 grid with radius 0.5; any wrong value moves, resizes or recolours one.
// As in POV-Ray, log is the base-10 logarithm (ln would be the natural one).
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -6> color rgb <1, 1, 1> }
#declare A = 2;
#declare B = -A / 4 + 3 * (1 - 0.5);          // 1
#declare V = <1, 2, 3> * 0.5 - <0.5, 1, 1.5>; // <0, 0, 0>
#declare Red = rgb <1, 0, 0>;
#declare Grey = rgb 0.5;
#declare White = rgb <1, 1, 1>;
sphere { <-2, 0.8, 0> + V, sqrt(0.25) pigment { color Red * 0.8 + Grey * 0.2 } }
sphere { <cos(pi) + 1, sin(pi/2) * 0.8, 0> * <1, 1, 1>, pow(2, -1) pigment { color rgb <abs(-0.2), max(0.3, 0.9), min(0.1, 2)> } }
sphere { 2*x + 0.8*y, B / 2 pigment { color rgb <mod(7, 2) * 0.2, floor(2.7) * 0.3, ceil(0.2) * 0.9> } }
sphere { <-2, -0.8, 0>, pow(10, log(0.5)) * exp(1) / 2.718281828459 pigment { color White - Red } }
sphere { <0, -degrees(radians(0.8)), 0>, tan(atan2(1, 1)) / 2 pigment { color rgb <asin(1) / pi, acos(1), 0.5> } }
sphere { <2, -0.8, 0> - z*0, 0.5 * (+1) pigment { color rgb (<1, 1, 1> / 4 + <0.5, 0.25, 0>) } }
