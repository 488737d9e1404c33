// The tracer against any value the render IR can hold: NaN, infinities, the largest and smallest
// doubles, zero and negative sizes, singular and non-finite transforms, iors of 0 or 1e300, any
// max_depth and min_weight. lower/ should keep such values out, but the tracer must not depend
// on it: every scene here must render every row, to the same pixels on 1 thread and on 3.
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "tests/unit/trace_test_util.h"
#include "trace/render.h"
#include "trace/tracer.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A fixed pseudo-random sequence (a 64-bit LCG): the same scenes on every machine.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed * 2654435761u + 1) {}
  uint64_t next() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return state_ >> 17;
  }
  int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }
  bool chance(int in) { return below(in) == 0; }

  // Mostly ordinary numbers, often the edges of what a double holds.
  double value() {
    static const double kEdges[] = {std::nan(""), kInf, -kInf, 1e308, -1e308, 1e300, 1e154, 1e-300,
                                    4.9e-324,     -0.0, 0.0,   1e17,  -1e17,  1e-17, 1e38,  -1e38};
    if (chance(3)) return kEdges[below(static_cast<int>(std::size(kEdges)))];
    return (static_cast<double>(below(2001)) - 1000.0) / 100.0;
  }
  double unit() { return chance(4) ? value() : static_cast<double>(below(101)) / 100.0; }
  Vec3 vec() { return {value(), value(), value()}; }
  Vec3 colour() { return {unit(), unit(), unit()}; }

 private:
  uint64_t state_;
};

ir::Shape shape(Random& r) {
  switch (r.below(8)) {
    case 0: return ir::Sphere{r.vec(), r.value()};
    case 1: return ir::Box{r.vec(), r.vec()};
    case 2: return ir::Cylinder{r.vec(), r.vec(), r.value(), r.chance(2)};
    case 3: return ir::Cone{r.vec(), r.value(), r.vec(), r.value(), r.chance(2)};
    case 4: return ir::Plane{r.vec(), r.value()};
    case 5: {
      ir::Quadric q;
      for (double* c : {&q.a, &q.b, &q.c, &q.d, &q.e, &q.f, &q.g, &q.h, &q.i, &q.j}) *c = r.value();
      return q;
    }
    case 6: return ir::Triangle{{r.vec(), r.vec(), r.vec()}};
    default:
      return ir::SmoothTriangle{{r.vec(), r.vec(), r.vec()}, ir::VertexNormals(r.vec(), r.vec(), r.vec())};
  }
}

ir::Transform transform(Random& r) {
  switch (r.below(5)) {
    case 0: return {};
    case 1: {  // singular: a scale by 0 on one axis, inverted as glm inverts it
      ir::Mat4 m(1.0);
      m[r.below(3)][0] = 0;
      m[0][0] = 0;
      return {false, m, glm::inverse(m)};
    }
    case 2: {  // any matrix, non-finite entries included, with its own "inverse"
      ir::Mat4 m(1.0), inv(1.0);
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k) {
          m[c][k] = r.value();
          inv[c][k] = r.value();
        }
      return {false, m, inv};
    }
    case 3: return test::transform(glm::scale(ir::Mat4(1.0), Vec3(r.value())));
    default: return test::transform(rotation(r.below(3), r.value()) * glm::translate(ir::Mat4(1.0), r.vec()));
  }
}

ir::Finish finish(Random& r) {
  ir::Finish f;
  f.ambient = r.colour();
  f.diffuse = r.unit();
  f.brilliance = r.value();
  f.phong = r.unit();
  f.phong_size = r.value();
  f.specular = r.unit();
  f.roughness = r.value();
  f.metallic = r.unit();
  // Reflection and transmission below 1 at most depths: the ray tree of a scene that reflects and
  // transmits everything doubles at each generation, and 2^256 rays would never end.
  f.reflection = r.chance(2) ? Vec3(0.0) : Vec3(0.5 * r.unit());
  static const double kIors[] = {1.0, 1.5, 0.0, -1.0, 1e-300, 1e17, 1e200, 1e308, kInf, std::nan("")};
  f.ior = kIors[r.below(static_cast<int>(std::size(kIors)))];
  return f;
}

ir::Scene scene(uint64_t seed) {
  Random r(seed);
  ir::Scene s;
  s.settings.compat = r.chance(2) ? ir::Compat::Povray37 : ir::Compat::Assignment;
  s.settings.ambient_light = r.colour();
  s.settings.background = r.colour();
  static const int kDepths[] = {INT_MIN, -1, 0, 1, 2, 5, 12};
  s.settings.max_depth = kDepths[r.below(static_cast<int>(std::size(kDepths)))];
  s.settings.min_weight = r.chance(3) ? r.value() : 1.0 / 255.0;
  if (!r.chance(4)) {
    s.camera.location = r.chance(2) ? Vec3(0, 0, -5) : r.vec();
    s.camera.direction = r.chance(2) ? Vec3(0, 0, 1) : r.vec();
    s.camera.up = r.chance(2) ? Vec3(0, 1, 0) : r.vec();
    s.camera.right = r.chance(2) ? Vec3(1.33, 0, 0) : r.vec();
  }
  for (int k = r.below(4); k > 0; --k) s.lights.push_back({r.vec(), r.colour(), {}});
  const int finishes = 1 + r.below(3);
  for (int k = 0; k < finishes; ++k) s.finishes.push_back(finish(r));
  for (int k = r.below(12); k > 0; --k) {
    ir::Object o = object(shape(r), transform(r));
    o.pigment = {r.colour(), r.chance(2) ? 0.5 * r.unit() : 0.0, r.chance(3) ? 0.5 * r.unit() : 0.0};
    // Now and then a dangling finish index: finish_of() then gives the default finish.
    o.finish = static_cast<uint32_t>(r.below(finishes + 1));
    o.no_shadow = r.chance(4);
    s.objects.push_back(o);
  }
  return s;
}

// Every row once, in order; the pixels, as the image file would get them.
std::vector<glm::vec3> render_all(const ir::Scene& s, int threads, int& rows_seen) {
  constexpr int kWidth = 7, kHeight = 5;
  std::vector<glm::vec3> pixels;
  rows_seen = 0;
  RenderOptions options{.width = kWidth, .height = kHeight, .threads = threads};
  render_rows(s, options, [&](const Rows& rows) {
    CHECK(rows.first == rows_seen);
    rows_seen += rows.count;
    pixels.insert(pixels.end(), rows.pixels, rows.pixels + static_cast<size_t>(rows.count) * rows.width);
  });
  return pixels;
}

bool same_bits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

}  // namespace

TEST_CASE("hostile IR: 400 scenes of edge values render every row, the same on 1 thread and on 3") {
  for (uint64_t seed = 0; seed < 400; ++seed) {
    CAPTURE(seed);
    const ir::Scene s = scene(seed);
    int rows1 = 0, rows3 = 0;
    const std::vector<glm::vec3> one = render_all(s, 1, rows1), three = render_all(s, 3, rows3);
    CHECK(rows1 == 5);
    CHECK(rows3 == 5);
    CHECK(same_bits(one, three));
  }
}

TEST_CASE("hostile IR: a max_depth of INT_MAX in a scene that reflects and transmits everything") {
  // Glass that is also a perfect mirror, inside a mirror box: the tree doubles at each generation
  // and only the depth stops it. At max_depth INT_MAX the tracer's own bound (256) would take for
  // ever at 2^256 rays, so the weight threshold is what must end it here: 0.6^k < 1/255 by k = 11.
  ir::Scene s;
  s.settings.max_depth = INT_MAX;
  s.lights.push_back({{0, 0, 0}, Vec3(1.0), {}});
  ir::Finish glass;
  glass.reflection = glass.reflection_min = Vec3(0.6);
  glass.ior = 1.5;
  s.finishes.push_back(glass);
  ir::Object sphere = object(ir::Sphere{{0, 0, 2}, 1});
  sphere.pigment = {Vec3(1.0), 0.6, 0};
  s.objects.push_back(sphere);
  ir::Object box = object(ir::Box{Vec3(-4), Vec3(4)});
  box.pigment = {Vec3(0.2), 0, 0};
  s.objects.push_back(box);
  s.finishes.push_back(glass);
  s.objects.back().finish = 1;
  int rows = 0;
  RenderStats stats;
  RenderOptions options{.width = 7, .height = 5, .threads = 2};
  render_rows(
      s, options, [&](const Rows& r) { rows += r.count; }, &stats);
  CHECK(rows == 5);
  CHECK(stats.camera_rays == 35u);
  CHECK(stats.reflected_rays + stats.refracted_rays > 35u);
}
