// The local lighting formula of docs/SEMANTICS.md, term by term, in both compat modes.
#include <cmath>
#include <numbers>

#include "tests/unit/trace_test_util.h"
#include "trace/lighting.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

ir::Material pigment(Vec3 c, double f = 0, double t = 0) {
  ir::Material m;
  m.color = c;
  m.filter = f;
  m.transmit = t;
  return m;
}

// The geometry used below: looking down +z at a surface facing -z, the light 60 degrees off the
// normal in the xz plane. N . L = cos 60 = 0.5; the mirror ray R = (0, 0, -1), so R . L = 0.5.
const Vec3 kD(0, 0, 1), kN(0, 0, -1);
const Vec3 kL(std::sin(std::numbers::pi / 3), 0, -0.5);
const Vec3 kLight(1, 0.5, 0.25);

}  // namespace

TEST_CASE("opacity and filter colour") {
  const ir::Material m = pigment({0.8, 0.6, 0.4}, 0.5, 0.25);
  CHECK(opacity(m) == doctest::Approx(0.25));
  check_vec(filter_colour(m), {0.8 * 0.5 + 0.25, 0.6 * 0.5 + 0.25, 0.4 * 0.5 + 0.25});
  CHECK(grey({1, 0, 0}) == doctest::Approx(0.297));
  CHECK(grey({0, 0, 1}) == doctest::Approx(0.114));
}

TEST_CASE("ambient: ambient * P.rgb * ambient_light * att") {
  ir::Material m = pigment({0.8, 0.6, 0.4});
  check_vec(ambient_term(m, m, Vec3(1.0)), {0.08, 0.06, 0.04});
  check_vec(ambient_term(m, m, Vec3(0.0)), {0, 0, 0});  // the assignment's default: no ambient light
  m.ambient = {0.2, 0.1, 0.5};
  check_vec(ambient_term(m, m, {1, 0.5, 1}), {0.16, 0.03, 0.2});
  m = pigment({0.8, 0.6, 0.4}, 0.25, 0.25);  // att = 0.5
  check_vec(ambient_term(m, m, Vec3(1.0)), {0.04, 0.03, 0.02});
}

TEST_CASE("diffuse: diffuse * att * (N.L)^brilliance * P.rgb * light") {
  ir::Material m = pigment({0.8, 0.6, 0.4});
  check_vec(diffuse_term(m, m, 0.5, Vec3(1.0)), {0.24, 0.18, 0.12});  // 0.5 * 0.6 * rgb
  check_vec(diffuse_term(m, m, 0.5, kLight), {0.24, 0.09, 0.03});
  m.brilliance = 2;  // 0.25 * 0.6 * rgb
  check_vec(diffuse_term(m, m, 0.5, Vec3(1.0)), {0.12, 0.09, 0.06});
  m = pigment({0.8, 0.6, 0.4}, 0.3, 0.2);  // att = 0.5
  check_vec(diffuse_term(m, m, 0.5, Vec3(1.0)), {0.12, 0.09, 0.06});
  m.diffuse = 0;
  check_vec(diffuse_term(m, m, 0.5, Vec3(1.0)), {0, 0, 0});
}

TEST_CASE("phong: phong * (R.L)^phong_size * light, not attenuated by filter or transmit") {
  ir::Material m = pigment({0.8, 0.6, 0.4});
  check_vec(phong_term(m, m, ir::Compat::Povray37, kD, kN, kL, kLight), {0, 0, 0});  // phong 0: none
  m.phong = 0.8;
  m.phong_size = 2;  // 0.8 * 0.5^2 = 0.2
  check_vec(phong_term(m, m, ir::Compat::Povray37, kD, kN, kL, kLight), {0.2, 0.1, 0.05});
  check_vec(phong_term(m, m, ir::Compat::Assignment, kD, kN, kL, kLight), {0.2, 0.1, 0.05});
  m.filter = 0.5;
  m.transmit = 0.3;
  check_vec(phong_term(m, m, ir::Compat::Povray37, kD, kN, kL, kLight), {0.2, 0.1, 0.05});
  // The mirror ray pointing away from the light (R . L < 0): no highlight.
  const Vec3 away(0, 0, 1);
  check_vec(phong_term(m, m, ir::Compat::Povray37, kD, kN, away, kLight), {0, 0, 0});
}

TEST_CASE("specular: specular * (N.H)^(1/roughness) * light, H = normalize(L - D)") {
  ir::Material m = pigment({0.8, 0.6, 0.4});
  m.specular = 0.4;
  m.roughness = 0.5;
  // L - D = (sin 60, 0, -1.5), |L - D| = sqrt 3, N . H = 1.5 / sqrt 3 = cos 30; cos^2 30 = 0.75.
  check_vec(specular_term(m, m, ir::Compat::Povray37, kD, kN, kL, kLight), {0.3, 0.15, 0.075});
  m.filter = 0.9;  // not attenuated either
  check_vec(specular_term(m, m, ir::Compat::Assignment, kD, kN, kL, kLight), {0.3, 0.15, 0.075});
}

TEST_CASE("metallic: the assignment's pigment colour versus POV-Ray's Fresnel blend") {
  ir::Material m = pigment({0.8, 0.6, 0.4});
  check_vec(metallic_factor(m, m, ir::Compat::Assignment, 0.5), {1, 1, 1});  // not metallic
  check_vec(metallic_factor(m, m, ir::Compat::Povray37, 0.5), {1, 1, 1});
  m.metallic = 1;
  check_vec(metallic_factor(m, m, ir::Compat::Assignment, 0.5), {0.8, 0.6, 0.4});
  // N . L = 0.5: x = acos(0.5) / (pi/2) = 2/3, F = 0.014567225 / (2/3 - 1.12)^2 - 0.011612903.
  const double f = 0.014567225 / ((2.0 / 3 - 1.12) * (2.0 / 3 - 1.12)) - 0.011612903;
  CHECK(f == doctest::Approx(0.0592703).epsilon(1e-5));
  check_vec(metallic_factor(m, m, ir::Compat::Povray37, 0.5),
            Vec3(1) + (1 - f) * (Vec3(0.8, 0.6, 0.4) - Vec3(1)));
  m.metallic = 0.5;  // half way to the pigment colour
  check_vec(metallic_factor(m, m, ir::Compat::Povray37, 0.5),
            Vec3(1) + 0.5 * (1 - f) * (Vec3(0.8, 0.6, 0.4) - Vec3(1)));
  // Head-on (N . L = 1): x = 0, F = 0.014567225 / 1.2544 - 0.011612903 = 0 (clamped), M = rgb.
  m.metallic = 1;
  check_vec(metallic_factor(m, m, ir::Compat::Povray37, 1.0), {0.8, 0.6, 0.4}, 1e-6);
  // Highlights take M: phong 0.8 at R . L = 0.5, size 2 -> 0.2 * M * light.
  m.phong = 0.8;
  m.phong_size = 2;
  check_vec(phong_term(m, m, ir::Compat::Assignment, kD, kN, kL, kLight),
            Vec3(0.2) * Vec3(0.8, 0.6, 0.4) * kLight);
  check_vec(phong_term(m, m, ir::Compat::Povray37, kD, kN, kL, kLight),
            Vec3(0.2) * (Vec3(1) + (1 - f) * (Vec3(0.8, 0.6, 0.4) - Vec3(1))) * kLight);
}

TEST_CASE("mirror: R = D - 2 (D.N) N") {
  check_vec(mirror(glm::normalize(Vec3(1, -1, 0)), {0, 1, 0}), glm::normalize(Vec3(1, 1, 0)));
  check_vec(mirror(kD, kN), {0, 0, -1});
}

// Hand computations of POV-Ray 3.7's reflectivity (ComputeReflectivity).
TEST_CASE("reflectivity: variable reflection by the angle, fresnel, metallic, exponent") {
  ir::Finish f;
  f.reflection = Vec3(1.0);
  f.reflection_min = Vec3(0.2);
  // Falloff 1: min + (1 - cos) (max - min); straight on it is min, at cos 0.5 halfway.
  CHECK(reflectivity(f, 1.0, 1.0, Vec3(1.0)).colour.x == doctest::Approx(0.2));
  CHECK(reflectivity(f, 0.5, 1.0, Vec3(1.0)).colour.x == doctest::Approx(0.6));
  CHECK(reflectivity(f, 0.5, 1.0, Vec3(1.0)).weight == doctest::Approx(1.0));
  f.reflection_falloff = 2;  // (1 - 0.5)^2 = 0.25
  CHECK(reflectivity(f, 0.5, 1.0, Vec3(1.0)).colour.x == doctest::Approx(0.2 + 0.25 * 0.8));
  // Fresnel straight on: ((n - 1) / (n + 1))^2 = 0.04 for n = 1.5; beyond the critical angle, max.
  ir::Finish g;
  g.reflection = Vec3(1.0);
  g.reflection_fresnel = true;
  const Reflectivity r = reflectivity(g, 1.0, 1.5, Vec3(1.0));
  CHECK(r.colour.y == doctest::Approx(0.04));
  CHECK(r.weight == doctest::Approx(0.04));
  CHECK(reflectivity(g, 0.1, 1.0 / 1.5, Vec3(1.0)).colour.z == doctest::Approx(1.0));
  // Metallic straight on (x = 0, F = 0.014567225 / 1.2544 - 0.011612903, about 0): the pigment's colour.
  ir::Finish m;
  m.reflection = m.reflection_min = Vec3(1.0);
  m.reflection_metallic = 1;
  const double fc = 0.014567225 / (1.12 * 1.12) - 0.011612903;
  CHECK(reflectivity(m, 1.0, 1.0, Vec3(0.5, 0.2, 1.0)).colour.x == doctest::Approx(1.0 - (1.0 - fc) * 0.5));
  // Exponent 1/2 (the scene's `exponent 2`): the mirror colour's square root.
  m.reflection_exponent = 0.5;
  const Reflectivity plain{Vec3(1.0), 1};
  CHECK(reflected(plain, m, Vec3(0.25)).x == doctest::Approx(0.5));
}
