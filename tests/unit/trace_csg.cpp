// CSG: scenes compiled from text, then asked through the tracer's World: where rays cross
// unions, intersections, differences, merges and clipped shapes, which child they hit, what is
// inside, and the IR that lowering builds. Every expected value is computed by hand from the
// shapes written in the case.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "lower_test_util.h"
#include "trace/world.h"

using namespace povc;
using lower::test::run;

namespace {

// A scene's World, and the nearest crossing of a ray through it.
struct Traced {
  std::unique_ptr<lower::test::Run> run;
  std::unique_ptr<trace::World> world;

  explicit Traced(const std::string& text) : run(lower::test::run(text)) {
    REQUIRE(run->errors() == 0);
    world = std::make_unique<trace::World>(*run->scene, 1);
  }
  // The distance to the nearest crossing (or -1), and the object hit.
  double hit(const ir::Vec3& from, const ir::Vec3& along, uint32_t* object = nullptr) const {
    trace::SurfaceHit h;
    trace::RenderStats stats;
    const trace::Ray ray{from, glm::normalize(along)};
    if (!world->nearest(ray, trace::kMinHitDistance, trace::kMaxDistance, h, stats)) return -1;
    if (object) *object = world->record(ray, h).object;
    return h.local.t;
  }
  bool inside(const ir::Vec3& p) const { return !world->containing(p).empty(); }
};

}  // namespace

TEST_CASE("csg: a top-level union is placed as its children, which take its surface and transform") {
  const auto r =
      run("union { sphere { 0, 1 } sphere { <3, 0, 0>, 1 pigment { rgb <0, 1, 0> } } "
          "pigment { rgb <1, 0, 0> } translate <0, 2, 0> }");
  REQUIRE(r->errors() == 0);
  REQUIRE(r->scene->objects.size() == 2);
  CHECK(!r->object(0).part);
  CHECK(r->object(0).pigment.color == ir::Vec3(1, 0, 0));  // the union's
  CHECK(r->object(1).pigment.color == ir::Vec3(0, 1, 0));  // its own
  lower::test::check_vec(lower::test::to_world(r->object(1), {3, 0, 0}), 3, 2, 0);
}

TEST_CASE("csg: a difference is an intersection node with its later children inverted") {
  const auto r = run("difference { box { -1, 1 } sphere { 0, 1.2 } cylinder { -x, x, 0.5 } }");
  REQUIRE(r->errors() == 0);
  REQUIRE(r->scene->objects.size() == 4);
  const auto& node = std::get<ir::Csg>(r->object(3).shape);
  CHECK(node.op == ir::CsgOp::Intersection);
  CHECK(node.children == std::vector<uint32_t>{0, 1, 2});
  CHECK(r->object(0).part);
  CHECK(!r->object(0).inverse);
  CHECK(r->object(1).inverse);
  CHECK(r->object(2).inverse);
  // Its box is the first child's: the inverted ones hold all space but themselves.
  const ir::Aabb box = ir::world_bounds(*r->scene, 3);
  CHECK(box.lo.x == doctest::Approx(-1).epsilon(1e-6));
  CHECK(box.hi.y == doctest::Approx(1).epsilon(1e-6));
}

TEST_CASE("csg: nested nodes of one kind are one node; an intersection's box is the overlap") {
  const auto r =
      run("intersection { sphere { 0, 2 } intersection { box { <0, -5, -5>, <5, 5, 5> } "
          "sphere { <1, 0, 0>, 2 } } }");
  REQUIRE(r->errors() == 0);
  REQUIRE(r->scene->objects.size() == 4);
  CHECK(std::get<ir::Csg>(r->object(3).shape).children.size() == 3);
  // x: [-2, 2] & [0, 5] & [-1, 3] = [0, 2]; y: [-2, 2] & [-5, 5] & [-2, 2].
  const ir::Aabb box = ir::world_bounds(*r->scene, 3);
  CHECK(box.lo.x == doctest::Approx(0));
  CHECK(box.hi.x == doctest::Approx(2));
  CHECK(box.lo.y == doctest::Approx(-2));
}

TEST_CASE("csg: rays through an intersection (a lens) and a difference (a box with a hole)") {
  // Two spheres of radius 1 centred at z = -0.5 and z = +0.5: the lens spans z in [-0.5, 0.5]
  // on the axis. A ray from z = -5 along +z enters it at z = -0.5 (the far sphere's surface).
  const Traced lens("intersection { sphere { <0, 0, -0.5>, 1 } sphere { <0, 0, 0.5>, 1 } }");
  CHECK(lens.hit({0, 0, -5}, {0, 0, 1}) == doctest::Approx(4.5));
  // At x = 0.9 a point is in both only if |z + 0.5| and |z - 0.5| are both below
  // sqrt(1 - 0.81) = 0.436, which no z is: a miss.
  CHECK(lens.hit({0.9, 0, -5}, {0, 0, 1}) == -1);
  CHECK(lens.inside({0, 0, 0}));
  CHECK(!lens.inside({0, 0, 0.7}));

  // A box [-1, 1]^3 with a ball of radius 0.5 at its centre taken out: from z = -5 the ray
  // meets the box at z = -1, then (from inside the box) the hole at z = -0.5.
  const Traced holed("difference { box { -1, 1 } sphere { 0, 0.5 } }");
  CHECK(holed.hit({0, 0, -5}, {0, 0, 1}) == doctest::Approx(4));
  CHECK(holed.hit({0, 0, -0.9}, {0, 0, 1}) == doctest::Approx(0.4));
  CHECK(holed.hit({0, 0, 0}, {0, 0, 1}) == doctest::Approx(0.5));  // from the hole, its wall
  CHECK(holed.inside({0, 0, 0.75}));
  CHECK(!holed.inside({0, 0, 0}));
  CHECK(!holed.inside({0, 0, 2}));
}

TEST_CASE("csg: a merge has no inner surfaces; a union nested in a node keeps them") {
  // Spheres of radius 1 at x = 0 and x = 1.5: from x = -5 along +x, the first is entered at
  // x = -1 and left at x = 1, the second entered at x = 0.5 and left at x = 2.5.
  const std::string pair = "sphere { 0, 1 } sphere { <1.5, 0, 0>, 1 }";
  const Traced merged("merge { " + pair + " }");
  CHECK(merged.hit({-5, 0, 0}, {1, 0, 0}) == doctest::Approx(4));
  CHECK(merged.hit({0, 0, 0}, {1, 0, 0}) == doctest::Approx(2.5));  // 0.5 and 1 are inner
  // The same pair as a union inside an intersection with a big box: the inner crossings stay.
  const Traced unioned("intersection { box { -10, 10 } union { " + pair + " } }");
  CHECK(unioned.hit({0, 0, 0}, {1, 0, 0}) == doctest::Approx(0.5));
}

TEST_CASE("csg: clipped_by keeps the crossings inside the clip, and moves with later transforms") {
  // A sphere of radius 1 clipped by the half-space y < 0.5 (plane y, 0.5): a ray down the
  // y axis from y = 5 passes the clipped-away top (y = 1) and meets the bottom, y = -1, 6 away.
  const Traced cut("sphere { 0, 1 clipped_by { plane { y, 0.5 } } }");
  CHECK(cut.hit({0, 5, 0}, {0, -1, 0}) == doctest::Approx(6));
  // A ray from the side at y = 0 meets the surface at x = -1, inside the clip.
  CHECK(cut.hit({-5, 0, 0}, {1, 0, 0}) == doctest::Approx(4));
  // Translated up by 1 after the clip: the clip moves too (plane at y = 1.5); written
  // before, it would not. From above: the sphere's bottom now at y = 0.
  const Traced moved("sphere { 0, 1 clipped_by { plane { y, 0.5 } } translate <0, 1, 0> }");
  CHECK(moved.hit({0, 5, 0}, {0, -1, 0}) == doctest::Approx(5));
  const Traced before("sphere { 0, 1 translate <0, 1, 0> clipped_by { plane { y, 0.5 } } }");
  // The clip stays at y = 0.5: the sphere (now y in [0, 2]) keeps only its part below 0.5.
  CHECK(before.hit({0, 5, 0}, {0, -1, 0}) == doctest::Approx(5));
  CHECK(before.hit({-5, 0.25, 0}, {1, 0, 0}) > 0);
  CHECK(before.hit({-5, 1.5, 0}, {1, 0, 0}) == -1);
}

TEST_CASE("csg: inverse swaps inside and outside; the hit names the child crossed") {
  const Traced inv("sphere { 0, 1 inverse }");
  CHECK(inv.inside({0, 5, 0}));
  CHECK(!inv.inside({0, 0, 0}));
  uint32_t object = 99;
  const Traced two("difference { box { -1, 1 pigment { rgb 1 } } sphere { <0, 0, -1>, 0.5 } }");
  // Into the bowl the sphere cuts in the front face: the ray meets the sphere's surface
  // (object 1) at z = -0.5.
  CHECK(two.hit({0, 0, -5}, {0, 0, 1}, &object) == doctest::Approx(4.5));
  CHECK(object == 1);
  CHECK(two.hit({0.9, 0, -5}, {0, 0, 1}, &object) == doctest::Approx(4));
  CHECK(object == 0);
}

// The expected line is also POV-Ray 3.7.0.10's #debug output for the same scene.
TEST_CASE("csg: inside, trace and max_extent of a CSG object in expressions") {
  const auto r =
      run("#declare D = difference { box { -1, 1 } sphere { 0, 0.5 } }\n"
          "#declare N = <0, 0, 0>;\n"
          "#declare P = trace(D, <0, 0, -5>, <0, 0, 1>, N);\n"
          "#debug concat(str(inside(D, <0, 0, 0.75>), 0, 0), \" \", str(inside(D, <0, 0, 0>), 0, 0), \" \", "
          "vstr(3, P, \",\", 0, 3), \" \", vstr(3, N, \",\", 0, 3), \" \", vstr(3, max_extent(D), \",\", 0, "
          "3))\n");
  REQUIRE(r->errors() == 0);
  CHECK(r->debug == "1 0 0.000,0.000,-1.000 0.000,0.000,-1.000 1.000,1.000,1.000");
}

TEST_CASE("csg: a union that shares its interior keeps its children in one medium") {
  const auto r =
      run("union { sphere { 0, 1 } sphere { <1, 0, 0>, 1 } sphere { <3, 0, 0>, 1 interior { ior 2 } } "
          "interior { ior 1.5 } }");
  REQUIRE(r->errors() == 0);
  // The second takes the first's medium; the third has an interior of its own.
  CHECK(r->scene->shared_media == std::vector<std::pair<uint32_t, uint32_t>>{{1, 0}});
}

TEST_CASE("csg: errors and warnings") {
  CHECK(run("union { }")->listing() == "1:1: warning: this union has no objects: it is left out\n");
  // A union of lights only is a light bank moved as one (POV-Ray's interior/iortest.pov).
  const auto bank = run("union { light_source { <1, 0, 0> color rgb 1 } light_source { <-1, 0, 0> color rgb 1 } "
                        "translate <0, 5, 0> }");
  CHECK(bank->listing().empty());
  REQUIRE(bank->scene->lights.size() == 2);
  lower::test::check_vec(bank->scene->lights[1].position, -1, 5, 0);
  CHECK(bank->scene->objects.empty());
  const auto bad = run("sphere { 0, 1 clipped_by { pigment { rgb 1 } } }");
  CHECK(bad->errors() == 1);
  CHECK(bad->listing().find("expected an object in clipped_by") != std::string::npos);
}
