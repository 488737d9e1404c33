// blob { [threshold T] components [sturm] [hierarchy on|off] modifiers }, as POV-Ray 3.7 reads it:
//   sphere { <center>, radius, [strength] S  [translate|rotate|scale|matrix|transform] }
//   cylinder { <end1>, <end2>, radius, [strength] S  [transforms] }
//   component S, radius, <center>      (the old form of a sphere)
// `sturm` and `hierarchy` are read by the common object modifiers (they change nothing here).
#include "trace/shape/blob.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"
#include "lower/transform.h"

namespace povc::lower {
namespace {

using grammar::kw;

// Whether a map is a rotation, a translation and a uniform scale only: POV-Ray then keeps a
// sphere component a sphere (moved and resized), else it becomes an ellipsoid; both give the
// same density, so only a similarity needs no matrix.
bool similarity(const Mat4& m, double& scale) {
  const glm::dmat3 l(m);
  const double a = glm::dot(l[0], l[0]), b = glm::dot(l[1], l[1]), c = glm::dot(l[2], l[2]);
  const double tol = 1e-12 * std::max({a, b, c});
  if (std::abs(a - b) > tol || std::abs(a - c) > tol) return false;
  if (std::abs(glm::dot(l[0], l[1])) > tol || std::abs(glm::dot(l[0], l[2])) > tol ||
      std::abs(glm::dot(l[1], l[2])) > tol)
    return false;
  scale = std::sqrt(a);
  return true;
}

// A component's block after its parameters: its transforms, up to the '}'. A texture of its own
// is a feature povc lacks (POV-Ray blends the components' textures by their densities).
void read_component_modifiers(ShapeReader& r, trace::BlobComponent& c, const Tok& open) {
  Interpreter& in = r.in();
  Mat4 to_world(1.0);
  for (;;) {  // each turn reads a token or fails
    const Tok t = in.peek();
    if (t.is_punct('}')) {
      in.skip();
      break;
    }
    if (t.is_end()) in.fail_unclosed(open, fmt::format("blob {}", open.text));
    if (auto x = in.read_transform_item()) {
      to_world = x->to_world * to_world;
      c.transformed = true;
      continue;
    }
    if (t.is_kw(kw("texture")) || t.is_kw(kw("pigment")) || t.is_kw(kw("finish")) || t.is_kw(kw("normal"))) {
      r.unsupported(fmt::format("'{}' in a blob component", t.text), t.range);
      in.skip();
      if (in.at_punct('{')) in.skip_balanced();
      continue;
    }
    in.fail(t.range, fmt::format("unexpected {} in a blob component", in.describe(t)),
            "a blob component takes translate, rotate, scale, matrix, transform (and texture, "
            "pigment, finish, normal), then '}'");
  }
  if (!c.transformed) return;
  double s = 1;
  if (c.kind == trace::BlobComponent::Kind::Sphere && similarity(to_world, s)) {
    c.a = Vec3(to_world * glm::dvec4(c.a, 1));
    c.radius *= s;
    c.transformed = false;
    return;
  }
  c.to_world = to_world;
}

// The strength, after an optional `strength` keyword.
double read_strength(ShapeReader& r, const char* what) {
  r.in().accept_kw(kw("strength"));
  return r.flt(what);
}

bool check_radius(ShapeReader& r, const Tok& where, double radius) {
  if (radius == 0) {
    r.in().warning(where.range, "a blob component of radius 0 has no effect; it is left out");
    return false;
  }
  return true;
}

ir::ModelRef read_blob(ShapeReader& r) {
  Interpreter& in = r.in();
  double threshold = 1;
  std::vector<trace::BlobComponent> components;
  for (;;) {
    const Tok t = in.peek();
    if (t.is_kw(kw("threshold"))) {
      in.skip();
      threshold = r.flt("the threshold of the blob (a float)");
    } else if (t.is_kw(kw("component"))) {
      in.skip();
      trace::BlobComponent c;
      c.strength = r.flt("the strength of the blob component (a float)");
      const Tok radius_tok = in.peek();
      c.radius = std::abs(r.flt("the radius of the blob component (a float)"));
      c.a = r.vec("the center of the blob component (a vector)");
      if (check_radius(r, radius_tok, c.radius)) components.push_back(c);
    } else if (t.is_kw(kw("sphere")) || t.is_kw(kw("cylinder"))) {
      in.skip();
      const Tok open = in.expect_punct('{', {"expected '{{' after '{}'", t.text});
      trace::BlobComponent c;
      c.a = r.vec("the center of the blob's sphere (a vector)");
      if (t.is_kw(kw("cylinder"))) {
        c.kind = trace::BlobComponent::Kind::Cylinder;
        c.b = r.vec("the second end of the blob's cylinder (a vector)");
      }
      const Tok radius_tok = in.peek();
      c.radius = std::abs(r.flt("the radius of the blob component (a float)"));
      c.strength = read_strength(r, "the strength of the blob component (a float)");
      if (c.kind == trace::BlobComponent::Kind::Cylinder && !r.standin() &&
          !(glm::length(c.b - c.a) >= 1e-10))
        r.reject(t.range, "this cylindrical blob component has its two ends at the same point");
      read_component_modifiers(r, c, open);
      if (check_radius(r, radius_tok, c.radius)) components.push_back(c);
    } else {
      break;
    }
  }
  if (r.standin()) return trace::make_blob(1, {trace::BlobComponent{}});
  if (components.empty() && !r.rejected())
    r.reject(r.keyword().range, "a blob needs at least one component: sphere { <0, 0, 0>, 1, 1 }");
  if (r.rejected()) return nullptr;
  bool positive = false;
  for (const auto& c : components) positive |= c.strength > 0;
  if (!positive && threshold > 0)
    r.in().warning(r.keyword().range, "this blob has no component of positive strength: it is empty");
  return trace::make_blob(threshold, std::move(components));
}

}  // namespace

extern const ShapeSyntax kBlobSyntax{
    kw("blob"),
    "a blob has a threshold and components: blob { threshold 0.6 sphere { <0, 0, 0>, 1, 1 } "
    "cylinder { <0, 0, 0>, <1, 0, 0>, 0.5, 1 } }",
    read_blob};

}  // namespace povc::lower
