// trace/cells and trace/fractal: crackle's and cells' random points and the fractals' values at
// chosen points, and how lower/ reads these patterns and their options. The expected values
// are hand computations from POV-Ray 3.7.0's definitions (its pattern.cpp, parstxtr.cpp and
// randomsequences.cpp), written next to the checks; the pictures are checked against POV-Ray
// by the conformance cases pat_crackle, pat_cells, normal_crackle, pat_spiral and pat_fractal.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "lower_test_util.h"
#include "trace/cells.h"
#include "trace/fractal.h"
#include "trace/noise.h"
#include "trace/pattern.h"
#include "trace/tiling.h"

using namespace povc;
using namespace povc::lower::test;
using trace::Vec3;

namespace {

// The first object's pigment pattern, from `sphere { 0, 1 pigment { BODY } }`.
ir::Pattern pattern_of(const std::string& body) {
  auto r = run("sphere { 0, 1 pigment { " + body + " } }\n");
  REQUIRE(r->scene);
  REQUIRE(r->errors() == 0);
  const ir::Scene& s = *r->scene;
  REQUIRE(s.objects.size() == 1);
  REQUIRE(s.objects[0].pigment.pattern < s.patterns.size());
  return s.patterns[s.objects[0].pigment.pattern];
}

// The random point POV-Ray puts in the unit cube at (x, y, z).
Vec3 cube_point(int x, int y, int z) {
  const size_t s = static_cast<size_t>(trace::lattice_hash(x, y, z));
  return {x + trace::pattern_random(s), y + trace::pattern_random(s + 1), z + trace::pattern_random(s + 2)};
}

}  // namespace

TEST_CASE("trace cells: the random table is a default-seeded mt19937's draws over 2^32, wrapping at 32768") {
  // mt19937 seeded 5489: first draws 3499211612, 581869302 (the standard's sequence).
  CHECK(trace::pattern_random(0) == 3499211612.0 / 4294967296.0);
  CHECK(trace::pattern_random(1) == 581869302.0 / 4294967296.0);
  CHECK(trace::pattern_random(32768) == trace::pattern_random(0));
  CHECK(trace::pattern_random(32769 + 5) == trace::pattern_random(6));
}

TEST_CASE("trace cells: cells is the table's value at the hash of the cube the point is in") {
  CHECK(trace::cells(Vec3(0.5, 0.5, 0.5)) == trace::pattern_random(static_cast<size_t>(trace::lattice_hash(0, 0, 0))));
  // floor, not truncation: -0.5 is in cube -1 (the hash takes the low 12 bits: -1 is 4095).
  CHECK(trace::cells(Vec3(-0.5, 2.5, -3.5)) ==
        trace::pattern_random(static_cast<size_t>(trace::lattice_hash(-1, 2, -4))));
  CHECK(trace::lattice_hash(-1, 2, -4) == trace::lattice_hash(4095, 2, 4092));
}

TEST_CASE("trace cells: crackle's distances to the cubes' random points") {
  ir::Crackle nearest;
  nearest.form = Vec3(1, 0, 0);
  const Vec3 p = cube_point(0, 0, 0);
  // At a cube's point the distance to the nearest point is 0.
  CHECK(trace::crackle(nearest, p, 2) == 0.0);
  // Half-way to another point, the nearest distance is at most half of theirs.
  const Vec3 q = cube_point(1, 0, 0);
  const Vec3 mid = 0.5 * (p + q);
  CHECK(trace::crackle(nearest, mid, 2) <= 0.5 * glm::length(q - p) + 1e-12);
  // Form <0,0,0> gives 0; an offset raises every distance: form <1,0,0> offset 0.3 at the point
  // is sqrt(0 + 0.3^2).
  ir::Crackle offset = nearest;
  offset.offset = 0.3;
  CHECK(trace::crackle(offset, p, 2) == doctest::Approx(0.3));
  // metric 1: the offset is added as it is.
  offset.metric = 1;
  CHECK(trace::crackle(offset, p, 2) == doctest::Approx(0.3));
  // The default form <-1,1,0> is d2 - d1, within [0, 1]; solid is the noise at the nearest point.
  const double v = trace::crackle(ir::Crackle{}, mid, 2);
  CHECK(v >= 0.0);
  CHECK(v <= 1.0);
  ir::Crackle solid;
  solid.solid = true;
  CHECK(trace::crackle(solid, p + Vec3(1e-3, 0, 0), 2) == trace::noise(p, 2));
}

TEST_CASE("trace fractal: mandel's and julia's values by hand") {
  ir::Fractal f;
  f.iterations = 10;
  // c = 1: z = 1, 2, 5 (|z|^2 = 25 > 4 at the 3rd step, col 1): exterior type 1 gives 1 / 10.
  CHECK(trace::fractal(f, Vec3(1, 0, 0)) == doctest::Approx(0.1));
  // c = 0 stays at 0: the interior, type 0, factor 1.
  CHECK(trace::fractal(f, Vec3(0, 0, 0)) == 1.0);
  f.interior_type = 1;  // sqrt of the least |z|^2 met: 0
  CHECK(trace::fractal(f, Vec3(0, 0, 0)) == 0.0);
  // Exponent 5 by the binomial sums: c = 1 -> 1, 2, 33: escapes at col 1.
  f.exponent = 5;
  CHECK(trace::fractal(f, Vec3(1, 0, 0)) == doctest::Approx(0.1));
  // (1 + i)^5 = -4 - 4i: with c = 0 julia from z = 1 + i, |z|^2 = 32 at col 0; exterior 6 is |z|.
  f.kind = ir::FractalKind::Julia;
  f.exterior_type = 6;
  f.exterior_factor = 0.5;
  CHECK(trace::fractal(f, Vec3(1, 1, 0)) == doctest::Approx(0.5 * std::sqrt(32.0)));
}

TEST_CASE("lower cells: crackle's, the spirals' and the fractals' words and options") {
  const ir::Pattern c = pattern_of("crackle form <1, 0.5, 0> metric <3, 0, 0> offset 0.25 solid");
  CHECK(c.kind == ir::PatternKind::Crackle);
  CHECK(c.crackle.form == Vec3(1, 0.5, 0));
  CHECK(c.crackle.metric == 3);
  CHECK(c.crackle.offset == 0.25);
  CHECK(c.crackle.solid);
  const ir::Pattern s = pattern_of("spiral2 5");
  CHECK(s.kind == ir::PatternKind::Spiral2);
  CHECK(s.arms == 5);
  CHECK(s.wave == ir::Wave::Triangle);
  const ir::Pattern m = pattern_of("magnet 2 julia <0.5, -0.25>, 40 interior 3, 2 exterior 8, 4");
  CHECK(m.kind == ir::PatternKind::Fractal);
  CHECK(m.fractal.kind == ir::FractalKind::Magnet2Julia);
  CHECK(m.fractal.julia_re == 0.5);
  CHECK(m.fractal.julia_im == -0.25);
  CHECK(m.fractal.iterations == 40);
  CHECK(m.fractal.interior_type == 3);
  CHECK(m.fractal.interior_factor == 2);
  CHECK(m.fractal.exterior_type == 8);
  CHECK(m.fractal.exterior_factor == 4);
  // mandel's own default map only at exponent 2 (POV-Ray picks it by the final kind).
  CHECK(pattern_of("mandel 10").map.size() == 5);
  CHECK(pattern_of("mandel 10 exponent 3").map.size() == 2);
  CHECK(pattern_of("julia <0, 1>, 10").map.size() == 2);
}

TEST_CASE("lower cells: the options' errors are positioned and name the pattern they belong to") {
  auto r = run(
      "sphere { 0, 1 pigment { bozo solid } }\n"
      "sphere { 0, 1 pigment { crackle exponent 3 } }\n"
      "sphere { 0, 1 pigment { magnet 3 mandel 10 } }\n"
      "sphere { 0, 1 pigment { magnet 1 bozo 10 } }\n"
      "sphere { 0, 1 pigment { mandel 0 } }\n"
      "sphere { 0, 1 pigment { mandel 9 interior 7, 1 } }\n"
      "sphere { 0, 1 normal { crackle 0.5 exterior 1, 1 } }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:30: error: 'solid' applies only to crackle, as in POV-Ray\n"
        "2:33: error: 'exponent' applies only to mandel or julia, as in POV-Ray\n"
        "3:32: error: the magnet's type is 1 or 2, not 3\n"
        "4:34: error: expected 'mandel' or 'julia' after the magnet's type\n"
        "5:32: error: mandel's iterations must be a whole number of at least 1, not 0\n"
        "6:43: error: the fractal's interior type is 0 to 6, not 7\n"
        "7:36: error: 'exterior' applies only to mandel, julia or magnet, as in POV-Ray\n");
  auto w = run("sphere { 0, 1 pigment { mandel 9 exponent 40 } }\n");
  CHECK(w->listing() == "1:43: warning: the exponent 40 is not one of 2 to 33: the default 2 is used, as in POV-Ray\n");
}

TEST_CASE("trace tiling: hand values, and a bad tiling number is an error") {
  // Tiling 1: the distance to the unit square's centre line, the larger of x and z: at
  // <0.25, 0, 0.5> x gives 2 |0.25 - 0.5| = 0.5, z gives 0.
  CHECK(trace::tiling(1, Vec3(0.25, 0, 0.5)) == 0.5);
  CHECK(trace::tiling(1, Vec3(-0.25, 0, 0.5)) == 0.5);  // mirrored about 0 (POV-Ray's fabs)
  CHECK(trace::tiling(0, Vec3(0.25, 0, 0.9)) == trace::tiling(1, Vec3(0.25, 0, 0.9)));
  // Tiling 10, squares offset by half a square every other row: z in [1, 2) moves x by 0.5.
  CHECK(trace::tiling(10, Vec3(0.0, 0, 1.5)) == 0.0);
  CHECK(trace::tiling(10, Vec3(0.5, 0, 0.5)) == 0.0);
  CHECK(pattern_of("tiling 25").tiling == 25);
  CHECK(pattern_of("tiling 40").tiling == 40);  // no such tiling: POV-Ray's square one
  CHECK(trace::tiling(40, Vec3(0.3, 0, 0.1)) == trace::tiling(1, Vec3(0.3, 0, 0.1)));
  auto e = run("sphere { 0, 1 pigment { tiling -3 } }\n");
  CHECK(e->listing() == "1:32: error: the tiling's number is 1 to 27, not -3\n");
}
