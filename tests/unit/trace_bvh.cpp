// Rounding boxes outwards to float, the slab test, and that the BVH finds exactly the hits a
// brute-force loop finds.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "tests/unit/trace_test_util.h"
#include "trace/bvh.h"
#include "trace/world.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

// A fixed pseudo-random sequence in [0, 1): the same on every machine (a 64-bit LCG).
class Uniform {
 public:
  explicit Uniform(uint64_t seed) : state_(seed) {}
  double operator()() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state_ >> 11) / static_cast<double>(1ull << 53);
  }

 private:
  uint64_t state_;
};

// The reference: the float nearest x, then one std::nextafter step if it went past x.
float below_reference(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float above_reference(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}
bool same_bits(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }

// The exact slab test, in double, that the tree's float test must never contradict by a "no":
// box (lo.xyz, hi.xyz), the ray met within (tmin, tmax), entered at `enter`. A NaN (0 * inf: a
// ray lying in a slab's plane) leaves the interval as it was.
bool exact_enters_box(const double* b, const Ray& ray, double tmin, double tmax, double& enter) {
  for (int a = 0; a < 3; ++a) {
    const double inv = 1.0 / ray.direction[a];
    const double near = inv < 0 ? b[a + 3] : b[a], far = inv < 0 ? b[a] : b[a + 3];
    const double t0 = (near - ray.origin[a]) * inv, t1 = (far - ray.origin[a]) * inv;
    tmin = t0 > tmin ? t0 : tmin;
    tmax = t1 < tmax ? t1 : tmax;
  }
  enter = tmin;
  return tmin <= tmax;
}

}  // namespace

TEST_CASE("float_below / float_above: the nearest float on that side, bit for bit as std::nextafter") {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTiny = std::numeric_limits<float>::denorm_min();
  // Zeros, ones, tiny and denormal values, the largest float and past it, infinities, an integer
  // a float cannot hold, and two of a bench scene's coordinates.
  // clang-format off
  const double edges[] = {0.0, -0.0, 1.0, -1.0, 0.1, -0.1, kTiny / 4, -kTiny / 4, kTiny, -kTiny, 1e-40, -1e-40,
                          3.4028234663852886e38, -3.4028234663852886e38, 1e39, -1e39, kInf, -kInf,
                          16777217.0, -16777217.0, 0.003, -253.654};
  // clang-format on
  for (const double x : edges) {
    CAPTURE(x);
    CHECK(same_bits(float_below(x), below_reference(x)));
    CHECK(same_bits(float_above(x), above_reference(x)));
    CHECK(static_cast<double>(float_below(x)) <= x);
    CHECK(static_cast<double>(float_above(x)) >= x);
  }
  // -0 rounding past a negative x goes to -denorm_min; +0 past a positive x to +denorm_min.
  CHECK(same_bits(float_below(-kTiny / 4), -std::numeric_limits<float>::denorm_min()));
  CHECK(same_bits(float_above(kTiny / 4), std::numeric_limits<float>::denorm_min()));
  Uniform u(7);
  for (int k = 0; k < 200000; ++k) {
    // Both signs, magnitudes from 1e-45 to 1e38, and values that are floats already.
    const double magnitude = std::pow(10.0, -45.0 + 83.0 * u());
    double x = (u() < 0.5 ? -1 : 1) * magnitude;
    if (k % 16 == 0) x = static_cast<float>(x);
    CAPTURE(x);
    REQUIRE(same_bits(float_below(x), below_reference(x)));
    REQUIRE(same_bits(float_above(x), above_reference(x)));
  }
}

TEST_CASE("slab test: through, beside, behind, and a ray lying in a face's plane, double and float") {
  const double box[6] = {0, 0, 0, 1, 1, 1};  // [0, 1]^3
  const float box_f[6] = {0, 0, 0, 1, 1, 1};
  auto enters = [&](Vec3 o, Vec3 d, double tmax = 1e30) {
    double enter;
    float enter_f;
    const bool exact = exact_enters_box(box, Ray{o, d}, 0, tmax, enter);
    // The float test may only say more; on these rays it says the same.
    CHECK(ray_enters_box(box_f, RaySlabs(Ray{o, d}), 1e-9, tmax, enter_f) == exact);
    return exact;
  };
  CHECK(enters({-1, 0.5, 0.5}, {1, 0, 0}));
  CHECK_FALSE(enters({-1, 1.5, 0.5}, {1, 0, 0}));
  CHECK_FALSE(enters({2, 0.5, 0.5}, {1, 0, 0}));        // box behind the ray
  CHECK_FALSE(enters({-1, 0.5, 0.5}, {1, 0, 0}, 0.5));  // box beyond tmax
  CHECK(enters({-1, 1.0, 0.5}, {1, 0, 0}));             // in the plane y = 1: 0 * inf
  CHECK(enters({-1, -1, 0.5}, glm::normalize(Vec3(1, 1, 0))));
  CHECK_FALSE(enters({-1, 0.5, 0.5}, glm::normalize(Vec3(1, 1, 0))));  // y = x + 1.5 misses
}

TEST_CASE("slab test: the entry distance, in float never later than the true one") {
  const double box[6] = {1, -1, -1, 3, 1, 1};
  const float box_f[6] = {1, -1, -1, 3, 1, 1};
  double enter = -1;
  REQUIRE(exact_enters_box(box, Ray{{0, 0, 0}, {1, 0, 0}}, 0, 1e30, enter));
  CHECK(enter == doctest::Approx(1));
  REQUIRE(exact_enters_box(box, Ray{{2, 0, 0}, {1, 0, 0}}, 0, 1e30, enter));
  CHECK(enter == 0);  // starting inside: the interval's own start
  float enter_f = -1;
  REQUIRE(ray_enters_box(box_f, RaySlabs(Ray{{0, 0, 0}, {1, 0, 0}}), 1e-4, 1e30, enter_f));
  CHECK(enter_f == doctest::Approx(1).epsilon(1e-5));
  CHECK(enter_f <= 1.0f);
  REQUIRE(ray_enters_box(box_f, RaySlabs(Ray{{2, 0, 0}, {1, 0, 0}}), 1e-4, 1e30, enter_f));
  CHECK(enter_f <= 1e-4f);
}

TEST_CASE("slab test in single precision: a ray to any point of a box's surface enters it") {
  // Origins far from the box (so that float rounds them), aimed at corners, edges and faces of
  // boxes whose bounds are floats (no outward rounding to help): the ray meets the closed box at
  // that point, so the conservative test must say so, however the rounding falls. tmax is the
  // hit's distance. (Without the rounding of the origin and the widening, a third of these
  // checks fail; with the rounding alone, one in seven.)
  Uniform rnd(777);
  for (int k = 0; k < 20000; ++k) {
    auto as_float = [](double x) { return static_cast<double>(static_cast<float>(x)); };
    const Vec3 lo(as_float(rnd() * 200 - 100), as_float(rnd() * 200 - 100), as_float(rnd() * 200 - 100));
    const Vec3 hi(as_float(lo.x + rnd() * 3 + 1e-3), as_float(lo.y + rnd() * 3 + 1e-3),
                  as_float(lo.z + rnd() * 3 + 1e-3));
    const float box[6] = {float(lo.x), float(lo.y), float(lo.z), float(hi.x), float(hi.y), float(hi.z)};
    // A point on the surface: each coordinate at lo, at hi, or inside; at least one on a face.
    Vec3 target;
    for (int a = 0; a < 3; ++a) {
      const double u = rnd();
      target[a] = u < 0.3 ? lo[a] : u < 0.6 ? hi[a] : lo[a] + rnd() * (hi[a] - lo[a]);
    }
    target[k % 3] = (k / 3) % 2 ? hi[k % 3] : lo[k % 3];
    const Vec3 origin(rnd() * 2000 - 1000, rnd() * 2000 - 1000, rnd() * 2000 - 1000);
    const Vec3 d = glm::normalize(target - origin);
    const double t = glm::length(target - origin);
    float enter;
    CHECK(ray_enters_box(box, RaySlabs(Ray{origin, d}), 1e-4, t, enter));
    CHECK(enter <= t);
  }
}

// A fixed pseudo-random cloud of `count` spheres, boxes and triangles, and a plane; 2,000 rays.
void check_against_brute_force(int count) {
  Uniform rnd(12345);
  ir::Scene s;
  s.finishes.push_back({});
  const double side = 20 * std::cbrt(count / 300.0);  // the density of the 300-object cloud
  for (int k = 0; k < count; ++k) {
    const Vec3 c = side * Vec3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
    ir::Object o;
    switch (k % 3) {
      case 0: o = object(ir::Sphere{c, 0.2 + rnd()}); break;
      case 1: o = object(ir::Box{c, c + Vec3(rnd(), rnd(), rnd())}); break;
      default: o = object(ir::Triangle{{c, c + Vec3(rnd(), 0, rnd()), c + Vec3(0, rnd(), rnd())}}); break;
    }
    s.objects.push_back(o);
  }
  s.objects.push_back(object(ir::Plane{{0, 1, 0}, -0.6 * side}));
  const World world(s);
  CHECK(world.bvh().node_count() > 1);
  RenderStats stats;
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r = ray(1.5 * side * Vec3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5),
                      {rnd() - 0.5, rnd() - 0.5, rnd() - 0.5});
    double best = std::numeric_limits<double>::infinity();
    uint32_t best_k = 0;
    for (const Primitive& p : world.primitives()) {
      ShapeHit h;
      if (intersect(p, r, 1e-4, best, h)) {
        best = h.t;
        best_k = p.object;
      }
    }
    SurfaceHit found;
    const bool hit = world.nearest(r, 1e-4, 1e30, found, stats);
    REQUIRE(hit == std::isfinite(best));
    if (hit) {
      ++hits;
      CHECK(world.primitives()[found.prim].object == best_k);
      CHECK(found.local.t == best);
    }
  }
  CHECK(hits > 100);
  // The hierarchy prunes: far fewer object tests than objects per ray.
  CHECK(stats.object_tests < 2000u * static_cast<uint64_t>(count + 1) / 4);
}

TEST_CASE("BVH nearest hits equal brute force, over few objects and over many") {
  check_against_brute_force(300);
  check_against_brute_force(5096);
}

TEST_CASE("World: built on 1 thread or on 3, the same primitives in the same order, the same hits") {
  // 30,000 objects, so that each of 3 threads gets a part: spheres (every 97th of radius 0,
  // degenerate), smooth triangles, boxes, and two planes among them.
  Uniform rnd(4242);
  ir::Scene s;
  s.finishes.push_back({});
  for (int k = 0; k < 30000; ++k) {
    const Vec3 c = 60.0 * Vec3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
    switch (k % 3) {
      case 0: s.objects.push_back(object(ir::Sphere{c, k % 97 == 0 ? 0.0 : 0.1 + rnd() * 0.3})); break;
      case 1: s.objects.push_back(object(ir::Box{c, c + Vec3(rnd(), rnd(), rnd()) * 0.5})); break;
      default: {
        // Vertex normals near the face's (or POV-Ray would call the triangle degenerate).
        const Vec3 a = c + Vec3(rnd(), 0, rnd()) + 0.1, b = c + Vec3(0, rnd(), rnd()) + 0.1;
        const Vec3 n = glm::normalize(glm::cross(a - c, b - c));
        s.objects.push_back(
            object(ir::SmoothTriangle{{c, a, b}, {n, n + Vec3(0.1, 0, 0), n + Vec3(0, 0.1, 0)}}));
        break;
      }
    }
    if (k == 12345 || k == 23456) s.objects.push_back(object(ir::Plane{{0, 1, 0}, -40.0 - k * 1e-3}));
  }
  const World one(s, 1), three(s, 3);
  REQUIRE(one.primitives().size() == s.objects.size());
  REQUIRE(three.primitives().size() == s.objects.size());
  CHECK(one.bvh().node_count() == three.bvh().node_count());
  CHECK(one.bvh().order() == three.bvh().order());
  int degenerate = 0;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const Primitive &a = one.primitives()[i], &b = three.primitives()[i];
    REQUIRE(a.object == b.object);
    CHECK(a.kind == b.kind);
    CHECK(a.smooth == b.smooth);
    CHECK(a.degenerate == b.degenerate);
    degenerate += a.degenerate;
  }
  CHECK(degenerate == 104);  // k = 0, 291, ... below 30,000: one sphere in 97 of every third object
  RenderStats stats;
  int hits = 0;
  for (int k = 0; k < 500; ++k) {
    const Ray r =
        ray(80.0 * Vec3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5), {rnd() - 0.5, rnd() - 0.5, rnd() - 0.5});
    SurfaceHit ha, hb;
    const bool a = one.nearest(r, 1e-4, 1e30, ha, stats), b = three.nearest(r, 1e-4, 1e30, hb, stats);
    REQUIRE(a == b);
    if (!a) continue;
    ++hits;
    CHECK(ha.prim == hb.prim);
    CHECK(ha.local.t == hb.local.t);
    CHECK(one.record(r, ha).normal == three.record(r, hb).normal);
  }
  CHECK(hits > 100);
}

// The objects containing p as the definition has it: every object tested, the infinite ones
// first, then the finite ones, each in scene order.
std::vector<uint32_t> containing_by_testing_all(const World& world, const Vec3& p) {
  std::vector<const Primitive*> by_object(world.primitives().size());
  for (const Primitive& prim : world.primitives()) by_object[prim.object] = &prim;
  std::vector<uint32_t> out;
  for (bool infinite : {true, false})
    for (const Primitive* prim : by_object)
      if (prim->finite != infinite && inside(*prim, p)) out.push_back(prim->object);
  return out;
}

void check_containing(int count) {
  Uniform rnd(99);
  ir::Scene s;
  s.finishes.push_back({});
  const double side = 6 * std::cbrt(count / 300.0);
  auto at = [&] { return side * Vec3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5); };
  // Small boxes blown up 1000 times: their inside test's kEpsilon in object space is 1e-7 in the
  // world, more than the tree's padding of the box; the bounds must cover it themselves.
  std::vector<std::pair<Vec3, double>> scaled_boxes;  // world centre, world half size
  s.objects.push_back(object(ir::Plane{{0, 1, 0}, 0.3 * side}));
  for (int k = 0; k < count; ++k) {
    const Vec3 c = at();
    switch (k % 5) {
      case 0: s.objects.push_back(object(ir::Sphere{c, 0.3 + rnd()})); break;
      case 1:
        s.objects.push_back(
            object(ir::Box{c, c + Vec3(rnd(), rnd(), rnd())}, transform(rotation(k % 3, 30))));
        break;
      case 2: s.objects.push_back(object(ir::Cylinder{c, c + Vec3(rnd(), 1, 0), 0.4, k % 2 == 0})); break;
      case 3: s.objects.push_back(object(ir::Cone{c, 0.6, c + Vec3(0, 1, rnd()), 0.1, k % 2 == 0})); break;
      default: {
        const double h = 1e-3 * (0.2 + rnd());
        s.objects.push_back(
            object(ir::Box{Vec3(-h), Vec3(h)},
                   transform(glm::translate(ir::Mat4(1.0), c) * glm::scale(ir::Mat4(1.0), Vec3(1e3)))));
        scaled_boxes.emplace_back(c, 1e3 * h);
        break;
      }
    }
    if (k == count / 2) s.objects.push_back(object(ir::Quadric{1, 1, 1, 0, 0, 0, 0, 0, 0, -side * side / 9}));
  }
  const World world(s);
  std::vector<Vec3> points;
  for (int k = 0; k < 3000; ++k) points.push_back(at());
  // Just outside a scaled box's face, within its inside test's tolerance.
  for (const auto& [c, h] : scaled_boxes) points.push_back(c + Vec3(h + 5e-8, 0, 0));
  int inside_some = 0, deep = 0;
  for (const Vec3& p : points) {
    const InteriorStack got = world.containing(p);
    const std::vector<uint32_t> want = containing_by_testing_all(world, p);
    CAPTURE(p);
    REQUIRE(got.size() == static_cast<int>(std::min<size_t>(want.size(), InteriorStack::kCapacity)));
    for (int k = 0; k < got.size(); ++k) CHECK(got[k] == want[k]);
    inside_some += !want.empty();
    deep += want.size() >= 3;
  }
  CHECK(inside_some > 1000);
  CHECK(deep > 50);
}

TEST_CASE(
    "World::containing: the objects around a point, in POV-Ray's order, as testing every object finds") {
  check_containing(300);
  check_containing(5096);
}

TEST_CASE("a walk ends for any ray: NaN in it, or starting far beyond every box") {
  // Two objects: the root node has six empty slots (once taken for inner children: the root).
  ir::Scene s;
  s.objects.push_back(object(ir::Sphere{{0, 0, 0}, 1}));
  s.objects.push_back(object(ir::Sphere{{5, 0, 0}, 1}));
  const World world(s, 1);
  RenderStats stats;
  SurfaceHit found;
  const double nan = std::nan("");
  // A NaN enters every slot in the slab test: the walk would go round the root for ever.
  CHECK_FALSE(world.nearest(Ray{{0, 0, -5}, {nan, 0, 1}}, 1e-4, 1e7, found, stats));
  CHECK_FALSE(world.nearest(Ray{{nan, 0, -5}, {0, 0, 1}}, 1e-4, 1e7, found, stats));
  uint32_t blocker = World::kNone;
  CHECK_FALSE(world.blocked(Ray{{0, 0, nan}, {0, 0, 1}}, 1e-3, 1e7, World::kNone, blocker, stats));
  // From 1e38 on every axis an empty slot's old +-1e30 box was absorbed by the origin in float,
  // and entered by a ray with a far enough end (a shadow ray to a light at 1e300).
  const Ray far{Vec3(1e38), -glm::normalize(Vec3(1.0))};
  CHECK_FALSE(world.nearest(far, 1e-4, 1e300, found, stats));
  CHECK_FALSE(world.blocked(far, 1e-3, 1e300, World::kNone, blocker, stats));
  // Only real children are visited: at most both objects, once each.
  uint64_t box_tests = 0;
  int visits = 0;
  double tmax = 1e300;
  world.bvh().traverse(far, 1e-4, tmax, box_tests, [&](uint32_t, double&) { return ++visits > 2; });
  CHECK(visits <= 2);
}

TEST_CASE("objects with boxes beyond float's range, or NaN, are built into a tree and found") {
  // A NaN box (an overflow in the scene's values) and boxes reaching past float's largest value
  // (1e300) sit among ordinary ones: the build must order them all, and the others still be hit.
  ir::Scene s;
  const double nan = std::nan("");
  for (int k = 0; k < 40; ++k) s.objects.push_back(object(ir::Sphere{{3.0 * k, 0, 0}, 1}));
  s.objects.push_back(object(ir::Sphere{{nan, 0, 0}, 1}));
  s.objects.push_back(object(ir::Sphere{{0, 0, 0}, 1e300}));
  s.objects.push_back(object(ir::Sphere{{1e300, 1e300, 0}, 1}));
  s.objects.push_back(object(ir::Sphere{{-1e300, 0, -1e300}, 1e299}));
  const World world(s, 1);
  RenderStats stats;
  for (int k = 0; k < 40; ++k) {
    SurfaceHit found;
    // From inside the sphere of radius 1e300 (whose surface is beyond reach): sphere k's front.
    REQUIRE(world.nearest(Ray{{3.0 * k, 0, -5}, {0, 0, 1}}, 1e-4, 1e7, found, stats));
    CHECK(world.primitives()[found.prim].object == static_cast<uint32_t>(k));
    CHECK(found.local.t == doctest::Approx(4));
  }
}
