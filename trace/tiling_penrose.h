// POV-Ray 3.7's Penrose tilings for the tiling pattern (trace/tiling.cpp): 25 (pentagons,
// stars, boats and diamonds), 26 (kites and darts) and 27 (rhombs), on the x-z plane.
#pragma once

namespace povc::trace {

double penrose_p1(double x, double z);
double penrose_p2_p3(double x, double z, bool rhombs);

}  // namespace povc::trace
