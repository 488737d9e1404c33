// Refraction directions, total internal reflection and the interior stack's transitions.
#include <cmath>
#include <vector>

#include "tests/unit/trace_test_util.h"
#include "trace/interior_stack.h"
#include "trace/refraction.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

TEST_CASE("refraction obeys Snell's law") {
  // 45 degrees into glass (eta = 1/1.5): sin t = sin 45 / 1.5.
  const Vec3 d = glm::normalize(Vec3(1, -1, 0)), n(0, 1, 0);
  Vec3 out;
  REQUIRE(refract(d, n, 1 / 1.5, out));
  const double s = std::sin(M_PI / 4) / 1.5;
  check_vec(out, {s, -std::sqrt(1 - s * s), 0});
  CHECK(glm::length(out) == doctest::Approx(1));
  // Head-on: no bending whatever eta.
  REQUIRE(refract({0, -1, 0}, n, 1 / 2.4, out));
  check_vec(out, {0, -1, 0});
  // eta = 1: straight on.
  REQUIRE(refract(d, n, 1.0, out));
  check_vec(out, d);
}

TEST_CASE("total internal reflection past the critical angle") {
  const Vec3 n(0, 1, 0);
  Vec3 out;
  // Glass to air (eta 1.5) at 45 degrees: 1.5 sin 45 = 1.06 > 1.
  CHECK_FALSE(refract(glm::normalize(Vec3(1, -1, 0)), n, 1.5, out));
  // At 40 degrees: 1.5 sin 40 = 0.964 < 1, it gets out, bent to asin(0.964).
  const double a = 40 * M_PI / 180;
  REQUIRE(refract({std::sin(a), -std::cos(a), 0}, n, 1.5, out));
  const double s = 1.5 * std::sin(a);
  check_vec(out, {s, -std::sqrt(1 - s * s), 0});
}

TEST_CASE("interior stack: enter and leave one object") {
  const std::vector<double> ior = {1.5, 1.33, 2.0};
  InteriorStack stack;
  CHECK(stack.cross(0, ior) == doctest::Approx(1 / 1.5));  // empty: enter, eta = 1 / ior
  CHECK(stack.size() == 1);
  CHECK(stack.top() == 0);
  CHECK(stack.cross(0, ior) == doctest::Approx(1.5));  // on top: leave into nothing
  CHECK(stack.empty());
}

TEST_CASE("interior stack: nested objects") {
  const std::vector<double> ior = {1.5, 1.33, 2.0};
  InteriorStack stack;
  stack.cross(0, ior);
  CHECK(stack.cross(2, ior) == doctest::Approx(1.5 / 2.0));  // enter 2 inside 0: ior_top / ior_O
  CHECK(stack.size() == 2);
  CHECK(stack.cross(2, ior) == doctest::Approx(2.0 / 1.5));  // leave 2 back into 0
  CHECK(stack.size() == 1);
  CHECK(stack.top() == 0);
}

TEST_CASE("interior stack: leaving an object that is not on top (overlap) keeps eta 1") {
  const std::vector<double> ior = {1.5, 1.33, 2.0};
  InteriorStack stack;
  stack.cross(0, ior);
  stack.cross(1, ior);
  CHECK(stack.cross(0, ior) == 1.0);  // 0 is deeper: removed, no bending
  CHECK(stack.size() == 1);
  CHECK(stack.top() == 1);
  CHECK_FALSE(stack.contains(0));
}

TEST_CASE("interior stack: a full stack drops further entries") {
  InteriorStack stack;
  for (uint32_t k = 0; k < InteriorStack::kCapacity + 5; ++k) stack.push(k);
  CHECK(stack.size() == InteriorStack::kCapacity);
  CHECK(stack.top() == InteriorStack::kCapacity - 1);
  CHECK(stack.remove(3));
  CHECK(stack.size() == InteriorStack::kCapacity - 1);
  CHECK(stack[3] == 4);
}

TEST_CASE("an eta too large to compute with is total internal reflection, never a NaN ray") {
  const Vec3 n(0, 1, 0);
  Vec3 out;
  // Out of a medium of ior 1e200 head-on: eta^2 overflows and k = 1 + inf * 0 is NaN.
  CHECK_FALSE(refract({0, -1, 0}, n, 1e200, out));
  // From 2^53 on, eta c - sqrt(k) rounds to eta c: the head-on result would be the zero vector.
  CHECK_FALSE(refract({0, -1, 0}, n, 1e17, out));
  // At an angle, the critical angle is all but zero: reflected.
  CHECK_FALSE(refract(glm::normalize(Vec3(1, -1, 0)), n, 1e200, out));
  // A NaN eta (an ior of NaN) is no refraction either.
  CHECK_FALSE(refract({0, -1, 0}, n, std::nan(""), out));
  // Into such a medium the ray goes on along the normal, as Snell's law says.
  REQUIRE(refract(glm::normalize(Vec3(1, -1, 0)), n, 1e-200, out));
  check_vec(out, {0, -1, 0});
}
