// Whole-ray behaviour: the lighting sum at a hit, shadows, reflection and transmission, weights
// and depth cut-offs, the camera's starting media. Small scenes whose pixels are worked by hand.
#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "tests/unit/trace_test_util.h"
#include "trace/progress.h"
#include "trace/render.h"
#include "trace/tracer.h"
#include "trace/world.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

// An object with surface `m`: its pigment, and its finish added to the scene's (one for each
// object: nothing here needs them shared).
void add_object(ir::Scene& s, ir::Shape shape, const ir::Material& m, bool no_shadow = false) {
  ir::Object o = object(shape);
  o.pigment = m;
  o.finish = static_cast<uint32_t>(s.finishes.size());
  s.finishes.push_back(m);
  o.no_shadow = no_shadow;
  s.objects.push_back(o);
}

ir::Material mirror_material(double reflection) {
  ir::Material m;  // black, no ambient, no diffuse: only what it reflects
  m.ambient = Vec3(0.0);
  m.diffuse = 0;
  m.reflection = m.reflection_min = Vec3(reflection);  // the same straight on and at grazing angles
  return m;
}

// The colour of the ray along +z from the origin.
Vec3 centre(const ir::Scene& s) {
  const World world(s);
  Tracer tracer(s, world);
  return tracer.camera_ray({{0, 0, 0}, {0, 0, 1}});
}

// The most stack a call of f takes, in bytes: f runs on a thread of its own (on a stack of
// kSize bytes), on a stack painted
// beforehand, and the lowest byte no longer as painted marks how deep it went (the thread's own
// bookkeeping at the top counts too, so this is an upper bound).
size_t stack_used(const std::function<void()>& f, size_t kSize = size_t{64} << 20) {
  constexpr unsigned char kPaint = 0xA5;
  auto* stack = static_cast<unsigned char*>(std::aligned_alloc(4096, kSize));
  REQUIRE(stack);
  std::memset(stack, kPaint, kSize);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstack(&attr, stack, kSize);
  pthread_t thread;
  auto run = [](void* p) -> void* {
    (*static_cast<const std::function<void()>*>(p))();
    return nullptr;
  };
  REQUIRE(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&f)) == 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
  size_t untouched = 0;
  while (untouched < kSize && stack[untouched] == kPaint) ++untouched;
  std::free(stack);
  return kSize - untouched;
}

}  // namespace

TEST_CASE("a lit sphere: ambient + diffuse + phong, summed") {
  // Sphere at z = 3, radius 1: the ray along +z hits (0, 0, 2), N = (0, 0, -1). The light at
  // (0, 0, -10) is straight behind the camera: N.L = 1 and R.L = 1.
  ir::Scene s;
  s.settings.ambient_light = Vec3(1.0);
  s.lights.push_back({{0, 0, -10}, {1, 0.5, 0.5}, {}});
  ir::Material m;
  m.color = {0.8, 0.6, 0.4};
  m.phong = 0.5;
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, m);
  // 0.1 rgb + 0.6 rgb light + 0.5 light
  check_vec(centre(s), Vec3(0.08, 0.06, 0.04) + Vec3(0.48, 0.18, 0.12) + Vec3(0.5, 0.25, 0.25));
  // A light behind the surface contributes nothing at all, highlights included.
  s.lights[0].position = {0, 0, 10};
  check_vec(centre(s), {0.08, 0.06, 0.04});
}

TEST_CASE("shadows: opaque blocks, filters tint twice, no_shadow is ignored") {
  ir::Scene s;
  s.lights.push_back({{0, 10, 0}, Vec3(1.0), {}});
  ir::Material glass;
  glass.color = {1, 0.5, 0.5};
  glass.filter = 1;
  add_object(s, ir::Sphere{{0, 5, 0}, 1}, glass);
  const World world(s);
  Tracer tracer(s, world);
  // From the origin up to the light at y = 10: through the sphere, in and out: filCol^2.
  check_vec(tracer.light_arriving(0, {0, 0, 0}, {0, 1, 0}, 10), {1, 0.25, 0.25});
  // Beside the sphere: nothing in the way.
  check_vec(tracer.light_arriving(0, {3, 0, 0}, {0, 1, 0}, 10), {1, 1, 1});
  // A light inside the sphere: only the first crossing lies between.
  check_vec(tracer.light_arriving(0, {0, 0, 0}, {0, 1, 0}, 5), {1, 0.5, 0.5});

  ir::Scene t = s;
  t.objects[0].pigment.filter = 0;  // opaque
  const World opaque_world(t);
  Tracer opaque(t, opaque_world);
  check_vec(opaque.light_arriving(0, {0, 0, 0}, {0, 1, 0}, 10), {0, 0, 0});
  // The remembered blocker must not darken a ray it does not cross.
  check_vec(opaque.light_arriving(0, {3, 0, 0}, {0, 1, 0}, 10), {1, 1, 1});
  check_vec(opaque.light_arriving(0, {0, 0, 0}, {0, 1, 0}, 10), {0, 0, 0});
  t.objects[0].no_shadow = true;
  const World ignored_world(t);
  Tracer ignored(t, ignored_world);
  check_vec(ignored.light_arriving(0, {0, 0, 0}, {0, 1, 0}, 10), {1, 1, 1});
}

TEST_CASE("shadows: a walk through listed (sphere, box) and searched (cylinder) crossings, interleaved") {
  // Along +y from the origin to a light at y = 20: a sphere (y 5..11) around a box (y 7..9),
  // then a cylinder (y 12..13). Each filters one channel by half at every crossing.
  ir::Scene s;
  s.lights.push_back({{0, 20, 0}, Vec3(1.0), {}});
  auto glass = [](Vec3 colour) {
    ir::Material m;
    m.color = colour;
    m.filter = 1;
    return m;
  };
  add_object(s, ir::Sphere{{0, 8, 0}, 3}, glass({0.5, 1, 1}));
  add_object(s, ir::Box{{-1, 7, -1}, {1, 9, 1}}, glass({1, 0.5, 1}));
  add_object(s, ir::Cylinder{{0, 12, 0}, {0, 13, 0}, 1, false}, glass({1, 1, 0.5}));
  const World world(s);
  Tracer tracer(s, world);
  check_vec(tracer.light_arriving(0, {0, 0, 0}, {0, 1, 0}, 20), {0.25, 0.25, 0.25});
  // From inside the box, lights at y = 12, 12.5 and 20: the box's exit, the sphere's exit, then
  // the cylinder's two crossings.
  check_vec(tracer.light_arriving(0, {0, 8, 0}, {0, 1, 0}, 4), {0.5, 0.5, 1});
  check_vec(tracer.light_arriving(0, {0, 8, 0}, {0, 1, 0}, 4.5), {0.5, 0.5, 0.5});
  check_vec(tracer.light_arriving(0, {0, 8, 0}, {0, 1, 0}, 20), {0.5, 0.5, 0.25});
}

TEST_CASE("reflection: what the mirror sees, scaled by the reflection colour") {
  // The ray along +z hits the mirror head-on and comes straight back: it sees the background.
  ir::Scene s;
  s.settings.background = {0.2, 0.4, 0.6};
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, mirror_material(0.5));
  check_vec(centre(s), {0.1, 0.2, 0.3});
}

TEST_CASE("max depth 1 shows no reflections; depth 2 shows one") {
  ir::Scene s;
  s.settings.background = {0.2, 0.4, 0.6};
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, mirror_material(1));
  s.settings.max_depth = 1;
  check_vec(centre(s), {0, 0, 0});
  s.settings.max_depth = 2;
  check_vec(centre(s), {0.2, 0.4, 0.6});
}

TEST_CASE("a reflected ray lighter than the weight threshold is not traced") {
  ir::Scene s;
  s.settings.background = Vec3(1.0);
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, mirror_material(0.003));  // 0.003 < 1/255
  check_vec(centre(s), {0, 0, 0});
  s.settings.min_weight = 0.001;
  check_vec(centre(s), {0.003, 0.003, 0.003});
}

TEST_CASE("transmission: local colour times att plus filCol times what lies behind") {
  // White sphere, filter f, ambient 1 in white ambient light, no diffuse, ior 1, blue background.
  // Exit surface: (1 - f) + f * background. Entry: (1 - f) + f * exit.
  ir::Scene s;
  s.settings.ambient_light = Vec3(1.0);
  s.settings.background = {0, 0, 1};
  ir::Material m;
  m.color = Vec3(1.0);
  m.filter = 0.5;
  m.ambient = Vec3(1.0);
  m.diffuse = 0;
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, m);
  check_vec(centre(s), {0.75, 0.75, 1.0});  // exit (0.5, 0.5, 1), entry 0.5 + 0.5 exit
  // Transmit works the same way: filCol = t.
  s.objects[0].pigment.filter = 0;
  s.objects[0].pigment.transmit = 0.5;
  check_vec(centre(s), {0.75, 0.75, 1.0});
  // filCol's grey 0.003 is below the bailout 1/255: nothing transmitted.
  s.objects[0].pigment.transmit = 0.003;
  check_vec(centre(s), {0.997, 0.997, 0.997});
}

TEST_CASE("a straight-through ray keeps its generation but is cut at the max depth like POV-Ray") {
  // Fully filtering white sphere, ior 1: every surface passes the ray straight on.
  ir::Scene s;
  s.settings.background = {0, 0, 1};
  ir::Material m;
  m.color = Vec3(1.0);
  m.filter = 1;
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, m);
  s.settings.max_depth = 2;  // two crossings, neither a new generation: the background shows
  check_vec(centre(s), {0, 0, 1});
  s.settings.max_depth = 1;  // POV-Ray 3.7 traces no continued ray at its max trace level
  check_vec(centre(s), {0, 0, 0});
}

TEST_CASE("refraction through a glass slab-sphere: entering and leaving bend back") {
  // Ray along +z through the centre of a glass sphere: no bending at normal incidence, so the
  // background shows through, filtered twice.
  ir::Scene s;
  s.settings.background = {1, 1, 1};
  ir::Material m;
  m.color = {1, 0.5, 1};
  m.filter = 1;
  m.ior = 1.5;
  m.diffuse = 0;
  add_object(s, ir::Sphere{{0, 0, 3}, 1}, m);
  check_vec(centre(s), {1, 0.25, 1});
}

TEST_CASE("the camera starts inside every object that contains it, infinite ones first") {
  ir::Scene s;
  const ir::Material m;
  add_object(s, ir::Sphere{{0, 0, 0}, 5}, m);                            // contains the camera
  add_object(s, ir::Sphere{{0, 0, 20}, 1}, m);                           // does not
  add_object(s, ir::Box{{-1, -1, -1}, {1, 1, 1}}, m);                    // contains it
  add_object(s, ir::Plane{{0, 1, 0}, 2}, m);                             // y < 2: contains it
  add_object(s, ir::Triangle{{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}}, m);  // never
  const World world(s);
  Tracer tracer(s, world);
  // POV-Ray's order (checked against it): the plane, then the finite objects in scene order.
  const InteriorStack& media = tracer.camera_media();
  REQUIRE(media.size() == 3);
  CHECK(media[0] == 3);
  CHECK(media[1] == 0);
  CHECK(media[2] == 2);
}

// A shiny red sphere over a plane under one light: reflections, highlights and shadows.
static ir::Scene sphere_over_plane() {
  ir::Scene s;
  s.settings.ambient_light = Vec3(1.0);
  s.lights.push_back({{-3, 5, -4}, Vec3(1.0), {}});
  ir::Material red;
  red.color = {0.9, 0.2, 0.2};
  red.phong = 0.8;
  red.reflection = red.reflection_min = Vec3(0.3);
  add_object(s, ir::Sphere{{0, 0.5, 4}, 1}, red);
  add_object(s, ir::Plane{{0, 1, 0}, -0.5}, ir::Material{});
  return s;
}

TEST_CASE("render: the same bytes for any thread count, stats filled") {
  const ir::Scene s = sphere_over_plane();
  RenderOptions one{.width = 70, .height = 50, .threads = 1}, four{.width = 70, .height = 50, .threads = 4};
  RenderStats stats1, stats4;
  const Image a = render(s, one, &stats1), b = render(s, four, &stats4);
  REQUIRE(a.pixels.size() == 70u * 50u);
  CHECK(a.pixels == b.pixels);
  CHECK(stats1.camera_rays == 70u * 50u);
  CHECK(stats1.camera_rays == stats4.camera_rays);
  CHECK(stats1.reflected_rays == stats4.reflected_rays);
  CHECK(stats1.reflected_rays > 0);
  CHECK(stats1.shadow_rays > 0);
  CHECK(stats1.shadow_rays == stats4.shadow_rays);
  CHECK(stats1.box_tests > 0);
  CHECK(stats1.object_tests > 0);  // (not equal: the shadow cache's hints depend on the tile order)
}

TEST_CASE("render_rows: every row once, top to bottom, the same pixels as the whole image") {
  const ir::Scene s = sphere_over_plane();
  for (int threads : {1, 3}) {
    CAPTURE(threads);
    const RenderOptions options{
        .width = 45, .height = 70, .threads = threads};  // 70 rows: bands of 32, 32 and 6
    std::vector<glm::vec3> seen;
    int next_row = 0, calls = 0;
    render_rows(s, options, [&](const Rows& rows) {
      CHECK(rows.width == 45);
      CHECK(rows.first == next_row);
      CHECK(rows.count > 0);
      next_row = rows.first + rows.count;
      ++calls;
      seen.insert(seen.end(), rows.pixels, rows.pixels + static_cast<ptrdiff_t>(rows.count) * rows.width);
    });
    const Image image = render(s, options);
    CHECK(next_row == 70);
    CHECK(calls == 3);
    REQUIRE(seen.size() == image.pixels.size());
    CHECK(std::equal(seen.begin(), seen.end(), image.pixels.begin()));
  }
}

// The stack the deepest ray trees take, against a budget of three quarters of the smallest stack
// a thread gets by default (2 MiB, where the stack size is unlimited; 8 MiB is usual). The
// sanitizer's frames are larger.
#if defined(__SANITIZE_ADDRESS__)
constexpr size_t kTracerStackBudget = size_t{16} << 20;
#else
constexpr size_t kTracerStackBudget = size_t{3} << 19;
#endif

TEST_CASE("between two mirrors the ray tree stops at kMaxTraceDepth, whatever max_depth says") {
  // Facing mirrors at z = -1 and z = 3, a light between them and a glass sphere off to the side
  // (so that shadow rays collect transparent casters): every bounce is a new generation.
  ir::Scene s;
  s.settings.max_depth = INT_MAX;
  s.settings.min_weight = 0;
  s.lights.push_back({{0, 0, 1}, {1, 1, 1}, {}});
  ir::Material mirror = mirror_material(1);
  mirror.diffuse = 0.5;
  add_object(s, ir::Plane{{0, 0, 1}, 3}, mirror);
  add_object(s, ir::Plane{{0, 0, 1}, -1}, mirror);
  ir::Material glass;
  glass.filter = 1;
  glass.ior = 1.5;
  add_object(s, ir::Sphere{{5, 5, 1}, 1}, glass);
  const World world(s, 1);
  RenderStats stats;
  const size_t used = stack_used([&] {
    Tracer tracer(s, world);
    tracer.camera_ray({{0, 0, 0}, {0, 0, 1}});
    stats = tracer.stats();
  });
  CHECK(stats.camera_rays == 1);
  CHECK(stats.reflected_rays == kMaxTraceDepth - 1);
  MESSAGE("stack for ", kMaxTraceDepth, " generations: ", used, " bytes");
  CHECK(used < kTracerStackBudget);
}

TEST_CASE("through 2,000 nested glass spheres of ior 1 the rays stop at kMaxRayNesting") {
  // Every crossing passes the ray straight on at the same generation: only the nesting bound
  // stops it (4,000 crossings otherwise, and 20,000 spheres overflowed the stack).
  ir::Scene s;
  s.settings.min_weight = 0;
  s.settings.background = {0, 0, 1};
  ir::Material glass;
  glass.color = Vec3(1.0);
  glass.filter = 1;
  for (int k = 1; k <= 2000; ++k) add_object(s, ir::Sphere{{0, 0, 0}, 0.01 * k}, glass);
  const World world(s, 1);
  RenderStats stats;
  const size_t used = stack_used([&] {
    Tracer tracer(s, world);
    tracer.camera_ray({{0, 0, -100}, {0, 0, 1}});
    stats = tracer.stats();
  });
  CHECK(stats.refracted_rays == kMaxRayNesting - 1);
  MESSAGE("stack for ", kMaxRayNesting, " nested rays: ", used, " bytes");
  CHECK(used < kTracerStackBudget);
}

// Inside a box of six mirrors, a glass sphere that is a mirror too: every hit on it spawns two
// rays of undiminished weight, and at the depth of 256 the ray tree has no end in sight.
static ir::Scene runaway() {
  ir::Scene s;
  s.settings.max_depth = 256;
  s.settings.min_weight = 0;
  s.lights.push_back({{0, 1, -1}, Vec3(1.0), {}});
  s.camera.location = {0, 0, -1};
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-2.0, 2.0}) {
      Vec3 n(0.0);
      n[axis] = 1;
      add_object(s, ir::Plane{n, side}, mirror_material(1));
    }
  ir::Material glass = mirror_material(1);
  glass.filter = 1;
  glass.color = Vec3(1.0);
  glass.ior = 1.5;
  add_object(s, ir::Sphere{{0, 0, 0}, 0.5}, glass);
  return s;
}

TEST_CASE("render_rows: a stop asked for ends the render, unfinished, and hands on nothing more") {
  const ir::Scene s = sphere_over_plane();
  std::atomic<bool> stop{true};
  RenderOptions options{.width = 40, .height = 40, .threads = 2};
  options.stop = &stop;
  int rows = 0;
  CHECK_FALSE(render_rows(s, options, [&](const Rows& r) { rows += r.count; }));
  CHECK(rows == 0);
  stop = false;
  CHECK(render_rows(s, options, [&](const Rows& r) { rows += r.count; }));
  CHECK(rows == 40);
}

TEST_CASE("render_rows: a ray tree without end gets one warning, and a stop then ends it in moments") {
  const ir::Scene s = runaway();
  std::atomic<bool> stop{false};
  std::vector<std::string> warnings;
  // 64x64: the image would take hours at the rate seen even where rays are slow (under the
  // sanitizers), as the warning wants of a pixel of 100,000 rays.
  RenderOptions options{.width = 64, .height = 64, .threads = 2};
  options.stop = &stop;
  options.warn = [&](const std::string& message) {
    warnings.push_back(message);
    stop = true;
  };
  RenderStats stats;
  const auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(render_rows(
      s, options, [](const Rows&) {}, &stats));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("the ray tree is growing without bound") != std::string::npos);
  CHECK(warnings[0].find("(max depth 256)") != std::string::npos);
  // The warning comes after 2 s of rendering; the stop takes effect at once.
  CHECK(seconds < 30);
  CHECK(stats.reflected_rays > 1000000u);
}

TEST_CASE("rough_duration: a long time, roughly") {
  CHECK(rough_duration(42) == "42 s");
  CHECK(rough_duration(600) == "10 minutes");
  CHECK(rough_duration(3 * 3600) == "3.0 hours");
  CHECK(rough_duration(10 * 86400) == "10 days");
  CHECK(rough_duration(3e9) == "95 years");
  CHECK(rough_duration(1e308 * 10) == "for ever");
}

TEST_CASE("on a thread with a small stack, the rays stop short of its end instead of overflowing it") {
  // 2,000 nested glass spheres need some 1 MiB of stack for kMaxRayNesting rays; a thread of
  // 640 KiB (a small ulimit -s) traces as deep as its stack allows, and returns.
  ir::Scene s;
  s.settings.min_weight = 0;
  ir::Material glass;
  glass.color = Vec3(1.0);
  glass.filter = 1;
  for (int k = 1; k <= 2000; ++k) add_object(s, ir::Sphere{{0, 0, 0}, 0.01 * k}, glass);
  const World world(s, 1);
  RenderStats stats;
#if defined(__SANITIZE_ADDRESS__)
  constexpr size_t kSmall = size_t{3} << 20;  // its frames are larger, and so is the reserve
#else
  constexpr size_t kSmall = size_t{640} << 10;
#endif
  const size_t used = stack_used(
      [&] {
        Tracer tracer(s, world);
        tracer.camera_ray({{0, 0, -100}, {0, 0, 1}});
        stats = tracer.stats();
      },
      kSmall);
  CHECK(used < kSmall);
  CHECK(stats.refracted_rays > 100u);
  CHECK(stats.refracted_rays < static_cast<uint64_t>(kMaxRayNesting - 1));
}
