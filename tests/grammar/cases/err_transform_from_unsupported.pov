// A transform made from a value povc cannot compute yet (a spline's) names that feature where
// it is used, not a singular matrix or a wrong kind.
#declare S = spline { linear_spline 0, <0, 0, 0>, 1, <1, 1, 1> }
#declare P = S(0.5);
#declare T = transform { matrix <P.x, 0, 0, 0, P.y, 0, 0, 0, P.z, 0, 0, 0> }
sphere { 0, 1 transform { T } }
sphere { 0, 1 transform T }
