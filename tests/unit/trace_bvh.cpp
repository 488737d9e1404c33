// The slab test, and that the BVH finds exactly the hits a brute-force loop finds.
#include <cmath>
#include <cstdint>
#include <limits>

#include "tests/unit/trace_test_util.h"
#include "trace/bvh.h"
#include "trace/world.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

TEST_CASE("slab test: through, beside, behind, and a ray lying in a face's plane") {
  const double box[6] = {0, 0, 0, 1, 1, 1};  // [0, 1]^3
  auto enters = [&](Vec3 o, Vec3 d, double tmax = 1e30) {
    double enter;
    return ray_enters_box(box, RaySlabs(Ray{o, d}), 0, tmax, enter);
  };
  CHECK(enters({-1, 0.5, 0.5}, {1, 0, 0}));
  CHECK_FALSE(enters({-1, 1.5, 0.5}, {1, 0, 0}));
  CHECK_FALSE(enters({2, 0.5, 0.5}, {1, 0, 0}));        // box behind the ray
  CHECK_FALSE(enters({-1, 0.5, 0.5}, {1, 0, 0}, 0.5));  // box beyond tmax
  CHECK(enters({-1, 1.0, 0.5}, {1, 0, 0}));             // in the plane y = 1: 0 * inf
  CHECK(enters({-1, -1, 0.5}, glm::normalize(Vec3(1, 1, 0))));
  CHECK_FALSE(enters({-1, 0.5, 0.5}, glm::normalize(Vec3(1, 1, 0))));  // y = x + 1.5 misses
}

TEST_CASE("slab test: the entry distance") {
  const double box[6] = {1, -1, -1, 3, 1, 1};
  double enter = -1;
  REQUIRE(ray_enters_box(box, RaySlabs(Ray{{0, 0, 0}, {1, 0, 0}}), 0, 1e30, enter));
  CHECK(enter == doctest::Approx(1));
  REQUIRE(ray_enters_box(box, RaySlabs(Ray{{2, 0, 0}, {1, 0, 0}}), 0, 1e30, enter));
  CHECK(enter == 0);  // starting inside: the interval's own start
}

TEST_CASE("BVH nearest hits equal brute force over many objects") {
  // A fixed pseudo-random cloud of spheres, boxes and triangles, and a plane.
  uint64_t seed = 12345;
  auto rnd = [&seed] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) / static_cast<double>(1ull << 53);
  };
  ir::Scene s;
  s.materials.push_back({});
  for (int k = 0; k < 300; ++k) {
    const Vec3 c(rnd() * 20 - 10, rnd() * 20 - 10, rnd() * 20 - 10);
    ir::Object o;
    switch (k % 3) {
      case 0: o = object(ir::Sphere{c, 0.2 + rnd()}); break;
      case 1: o = object(ir::Box{c, c + Vec3(rnd(), rnd(), rnd())}); break;
      default: o = object(ir::Triangle{{c, c + Vec3(rnd(), 0, rnd()), c + Vec3(0, rnd(), rnd())}}); break;
    }
    s.objects.push_back(o);
  }
  s.objects.push_back(object(ir::Plane{{0, 1, 0}, -12}));
  const World world(s);
  CHECK(world.bvh().nodes().size() > 1);
  RenderStats stats;
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r =
        ray({rnd() * 30 - 15, rnd() * 30 - 15, rnd() * 30 - 15}, {rnd() - 0.5, rnd() - 0.5, rnd() - 0.5});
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
  CHECK(stats.object_tests < 2000u * 301u / 4);
}
