// Objects: each shape's parameters read and checked (commas between them optional, as in
// POV-Ray), then the modifiers in written order. `object { NAME ... }` copies the declared object
// (its own transforms first, then the new ones; new surface items modify a copy of its surface).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "grammar/keywords.h"
#include "lower/features.h"
#include "lower/interp.h"
#include "lower/scene_builder.h"
#include "lower/shape/shape_syntax.h"
#include "lower/transform.h"

namespace povc::lower {

using grammar::kw;

namespace {

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const double area2 = glm::length(glm::cross(e1, e2));
  return !(area2 > 1e-12 * glm::length(e1) * glm::length(e2));
}

// The object keywords, the shapes first in the order of ir::Shape's alternatives.
constexpr std::string_view kObjectWords[] = {"sphere",  "box",      "cylinder",        "cone",  "plane",
                                             "quadric", "triangle", "smooth_triangle", "object"};
// The keywords that start a statement of their own.
constexpr std::string_view kStatementStarts[] = {
    "sphere",          "box",        "cylinder", "cone",         "plane",      "quadric", "triangle",
    "smooth_triangle", "object",     "union",    "intersection", "difference", "merge",   "light_source",
    "global_settings", "background", "camera"};

std::string_view shape_name(const ir::Shape& s) {
  if (const auto* m = std::get_if<ir::ModelRef>(&s)) return (*m)->keyword();
  return std::holds_alternative<ir::Csg>(s) ? "CSG object" : kObjectWords[s.index()];
}

constexpr const char* kSphereHelp = "a sphere needs a center and a radius: sphere { <x, y, z>, radius }";
constexpr const char* kBoxHelp = "a box is given by two opposite corners: box { <x1, y1, z1>, <x2, y2, z2> }";
constexpr const char* kCylinderHelp =
    "a cylinder needs two end points and a radius: cylinder { <base>, <cap>, radius }";
constexpr const char* kConeHelp =
    "a cone needs two end points, each with a radius: cone { <base>, base_radius, <cap>, cap_radius }";
constexpr const char* kPlaneHelp = "a plane is given by its normal and its distance: plane { <0, 1, 0>, 0 }";
constexpr const char* kQuadricHelp =
    "a quadric has four parts: quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }";
constexpr const char* kTriangleHelp = "a triangle has three corners: triangle { <a>, <b>, <c> }";
constexpr const char* kSmoothHelp =
    "a smooth_triangle has three corners, each followed by its normal: smooth_triangle { <a>, <na>, <b>, "
    "<nb>, "
    "<c>, <nc> }";

constexpr std::string_view kModifiers[] = {"pigment", "finish",     "texture", "interior",  "translate",
                                           "rotate",  "scale",      "matrix",  "transform", "no_shadow", "no_image", "no_reflection", "double_illuminate",
                                           "inverse", "clipped_by", "normal"};
constexpr std::string_view kCylinderModifiers[] = {
    "pigment", "finish",    "texture",   "interior", "translate",  "rotate", "scale",
    "matrix",  "transform", "no_shadow", "inverse",  "clipped_by", "open",   "normal", "no_image", "no_reflection", "double_illuminate"};

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool has_open_modifiers(const Tok& keyword) {
  return keyword.is_kw(kw("cylinder")) || keyword.is_kw(kw("cone"));
}

}  // namespace

void transform_object(ObjectValue& o, const Xform& x) {
  o.transform = then(o.transform, x);
  if (o.has_texture) transform_texture(o.texture, x.to_local);  // a texture moves with its object
}

bool Interpreter::starts_object(const Tok& t) const {
  if (t.kind != ast::TokenKind::Keyword) return false;
  switch (t.id) {
    case kw("sphere"):
    case kw("box"):
    case kw("cylinder"):
    case kw("cone"):
    case kw("plane"):
    case kw("quadric"):
    case kw("triangle"):
    case kw("smooth_triangle"):
    case kw("object"):
    case kw("union"):
    case kw("merge"):
    case kw("intersection"):
    case kw("difference"): return true;
    default:
      if (find_shape_syntax(t.id)) return true;
      return find_feature(Context::Statement, t.id) != nullptr && t.id != kw("sky_sphere") &&
             t.id != kw("fog") && t.id != kw("rainbow") && t.id != kw("media");
  }
}

// A shape's parameter: an expression, then an optional comma.
namespace {
struct ParamReader {
  Interpreter& in;
  const char* help;
  Vec3 vec(What what) {
    const Vec3 v = check(in.read_vector(what, help), what);
    in.accept_punct(',');
    return v;
  }
  double flt(What what) {
    const double v = in.read_float(what, help);
    if (!std::isfinite(v)) in.fail(in.last_range(), fmt::format("{} is not a finite number", what.str()));
    in.accept_punct(',');
    return v;
  }
  Vec3 check(const Vec3& v, const What& what) {
    if (!finite(v)) in.fail(in.last_range(), fmt::format("{} is not finite", what.str()));
    return v;
  }
};
}  // namespace

std::optional<ObjectValue> Interpreter::read_object(std::optional<Unsupported>& unsupported) {
  const Tok k = next();
  if (!starts_object(k)) fail(k.range, fmt::format("expected an object but found {}", describe(k)));
  const std::string word(k.text);
  if (k.id != kw("object") && find_feature(Context::Statement, k.id)) {
    if (!unsupported) unsupported = Unsupported{fmt::format("'{}'", word), k.range, {}};
    if (at_punct('{')) skip_balanced();
    return std::nullopt;
  }
  const Tok open = expect_punct('{', {"expected '{{' after '{}'", word});
  if (is_csg_keyword(k.id)) return read_csg(k, open, unsupported);
  const ShapeSyntax* syntax = find_shape_syntax(k.id);
  ObjectValue o;
  bool dropped = false;  // a degenerate triangle, dropped with a warning as POV-Ray does
  bool ok = true;
  auto with_help = [&](const char* help) { return ParamReader{*this, help}; };
  // Reads a parameter; its message names what it is and the shape's form.
  auto vec = [&](ParamReader& p, What what) {
    if (at_punct('}')) fail_expected(fmt::format("expected {}", what.str()), p.help);
    return p.vec(what);
  };
  auto flt = [&](ParamReader& p, What what) {
    if (at_punct('}')) fail_expected(fmt::format("expected {}", what.str()), p.help);
    return p.flt(what);
  };
  bool failed = false;
  item(failed, modifier_words(k), [&] {
    // A parameter that used a value povc cannot make yet (which stands in as 1): the object
    // is reported as unsupported, so its values are not checked.
    auto standin = [&] { return unsupported || (unsupported_sink_ && *unsupported_sink_); };
    switch (k.id) {
      case kw("sphere"): {
        ParamReader p = with_help(kSphereHelp);
        const Vec3 c = vec(p, "the center of the sphere (a vector such as <0, 1, 0>)");
        const Tok r_tok = peek();
        const double r = flt(p, "the radius of the sphere (a float)");
        if (r <= 0 && !standin()) {
          error(r_tok.range, fmt::format("the radius of a sphere must be positive, not {}", r));
          ok = false;
        }
        o.shape = ir::Sphere{c, r};
        break;
      }
      case kw("box"): {
        ParamReader p = with_help(kBoxHelp);
        const Vec3 a = vec(p, "the first corner of the box (a vector)");
        const Vec3 b = vec(p, "the second corner of the box (a vector)");
        o.shape = ir::Box{glm::min(a, b), glm::max(a, b)};
        break;
      }
      case kw("cylinder"): {
        ParamReader p = with_help(kCylinderHelp);
        const Vec3 base = vec(p, "the base point of the cylinder (a vector)");
        const Tok cap_tok = peek();
        const Vec3 cap = vec(p, "the cap point of the cylinder (a vector)");
        const Tok r_tok = peek();
        const double r = flt(p, "the radius of the cylinder (a float)");
        if (r <= 0 && !standin()) {
          error(r_tok.range, fmt::format("the radius of a cylinder must be positive, not {}", r));
          ok = false;
        }
        if (base == cap && !standin()) {
          error(k.range, "the base and the cap of this cylinder are the same point")
              .with_note(cap_tok.range, "the cap is here");
          ok = false;
        }
        o.shape = ir::Cylinder{base, cap, r, false};
        break;
      }
      case kw("cone"): {
        ParamReader p = with_help(kConeHelp);
        const Vec3 base = vec(p, "the base point of the cone (a vector)");
        const Tok r0_tok = peek();
        const double r0 = flt(p, "the base radius of the cone (a float)");
        const Tok cap_tok = peek();
        const Vec3 cap = vec(p, "the cap point of the cone (a vector)");
        const Tok r1_tok = peek();
        const double r1 = flt(p, "the cap radius of the cone (a float)");
        for (const auto& [r, t] : {std::pair{r0, r0_tok}, std::pair{r1, r1_tok}}) {
          if (r < 0 && !standin()) {
            error(t.range, fmt::format("the radius of a cone must not be negative, not {}", r));
            ok = false;
          }
        }
        if (r0 == 0 && r1 == 0 && !standin()) {
          error(k.range, "both radii of this cone are zero");
          ok = false;
        }
        if (base == cap && !standin()) {
          error(k.range, "the base and the cap of this cone are the same point")
              .with_note(cap_tok.range, "the cap is here");
          ok = false;
        }
        if (r0 == r1) {
          o.shape = ir::Cylinder{base, cap, r0, false};  // equal radii: a cylinder
        } else {
          o.shape = ir::Cone{base, r0, cap, r1, false};
        }
        break;
      }
      case kw("plane"): {
        ParamReader p = with_help(kPlaneHelp);
        const Tok n_tok = peek();
        const Vec3 n = vec(p, "the normal of the plane (a vector)");
        const double d = flt(p, "the distance of the plane (a float)");
        if (n == Vec3(0.0) && !standin()) {
          error(n_tok.range, "the normal of a plane must not be zero");
          ok = false;
        }
        o.shape = ir::Plane{ok ? glm::normalize(n) : Vec3(0, 1, 0), d};
        break;
      }
      case kw("quadric"): {
        ParamReader p = with_help(kQuadricHelp);
        const Vec3 abc = vec(p, "the squared-term coefficients <A, B, C> of the quadric");
        const Vec3 def = vec(p, "the mixed-term coefficients <D, E, F> of the quadric");
        const Vec3 ghi = vec(p, "the linear-term coefficients <G, H, I> of the quadric");
        const double j = flt(p, "the constant term J of the quadric (a float)");
        o.shape = ir::Quadric{abc.x, abc.y, abc.z, def.x, def.y, def.z, ghi.x, ghi.y, ghi.z, j};
        break;
      }
      case kw("triangle"): {
        ParamReader p = with_help(kTriangleHelp);
        const Vec3 a = vec(p, "the first corner of the triangle (a vector)");
        const Vec3 b = vec(p, "the second corner of the triangle (a vector)");
        const Vec3 c = vec(p, "the third corner of the triangle (a vector)");
        if (is_degenerate_triangle(a, b, c) && !standin()) {
          warning(k.range, "degenerate triangle: its corners are on one line; it is dropped");
          dropped = true;
        }
        o.shape = ir::Triangle{{a, b, c}};
        break;
      }
      case kw("smooth_triangle"): {
        ParamReader p = with_help(kSmoothHelp);
        Vec3 pts[3], normals[3];
        static constexpr const char* kOrdinal[] = {"first", "second", "third"};
        for (int i = 0; i < 3; ++i) {
          pts[i] = vec(p, {"the {} corner of the smooth_triangle (a vector)", kOrdinal[i]});
          const Tok n_tok = peek();
          normals[i] = vec(p, {"the normal at the {} corner of the smooth_triangle (a vector)", kOrdinal[i]});
          if (normals[i] == Vec3(0.0) && !standin()) {
            error(n_tok.range, "the normal of a smooth_triangle corner must not be zero");
            ok = false;
          }
        }
        if (ok && !standin() && is_degenerate_triangle(pts[0], pts[1], pts[2])) {
          warning(k.range, "degenerate triangle: its corners are on one line; it is dropped");
          dropped = true;
        }
        if (ok) {
          o.shape = ir::SmoothTriangle{
              {pts[0], pts[1], pts[2]},
              {glm::normalize(normals[0]), glm::normalize(normals[1]), glm::normalize(normals[2])}};
        }
        break;
      }
      case kw("object"): {
        const Tok inner = peek();
        if (inner.is(ast::TokenKind::Identifier)) {
          Symbol* s = symbols_.find(inner.text);
          if (s && s->kind == Kind::Macro) {
            skip();
            call_macro(inner, *std::get<std::shared_ptr<const MacroDef>>(s->value));
            if (!starts_object(peek()) && !peek().is(ast::TokenKind::Identifier))
              fail_expected(fmt::format("expected an object from the macro '{}'", inner.text));
            // The macro's object is read as if written here.
            auto sub = read_object_reference_or_inline(unsupported);
            if (!sub) {
              dropped = true;
            } else {
              o = std::move(*sub);
            }
            break;
          }
          auto sub = read_object_reference_or_inline(unsupported);
          if (!sub) {
            dropped = true;
          } else {
            o = std::move(*sub);
          }
        } else if (starts_object(inner)) {
          auto sub = read_object(unsupported);
          if (!sub) {
            dropped = true;
          } else {
            o = std::move(*sub);
          }
        } else if (inner.is_kw(kw("light_source"))) {
          fail(inner.range, "povc places a light_source written in object { } as a light only at top level");
        } else {
          std::string help = "write object { sphere { ... } } or object { Declared_Name }";
          if (inner.is(ast::TokenKind::Keyword)) {
            if (auto near = grammar::nearest_keyword(inner.text, kObjectWords))
              help = fmt::format("did you mean '{}'?", *near);
          }
          fail(inner.range,
               fmt::format(
                   "expected an object or the name of a declared object after 'object {{' but found {}",
                   describe(inner)),
               help);
        }
        break;
      }
      default: {
        if (!syntax) break;
        ShapeReader reader(*this, k, syntax->help, unsupported);
        ir::ModelRef model = syntax->read(reader);
        if (reader.rejected() || !model) {
          ok = false;
        } else {
          o.shape = std::move(model);
          if (syntax->placed) syntax->placed(o);
        }
        break;
      }
    }
  });
  failed |= !read_object_modifiers(o, k, open, unsupported);
  if (failed) throw StatementFailed{};  // every error of it is reported
  if (!ok || dropped || unsupported) return std::nullopt;
  o.origin = {k.range.file, k.range.begin, last_range_.end};
  return o;
}

// `object { NAME ... }`: the declared object (the read position is its name).
std::optional<ObjectValue> Interpreter::read_object_reference_or_inline(
    std::optional<Unsupported>& unsupported) {
  const Tok name = peek();
  if (starts_object(name)) return read_object(unsupported);
  skip();
  Symbol* s = named(name);
  if (s && s->kind == Kind::Macro) {
    // A macro that calls another for its object (shapes.inc's Round_Box_Union): read on.
    call_macro(name, *std::get<std::shared_ptr<const MacroDef>>(s->value));
    return read_object_reference_or_inline(unsupported);
  }
  if (!s && at_punct('{')) {
    // `object { sphre { ... } }`: a misspelled object keyword.
    Diagnostic& d = error(name.range, fmt::format("unknown keyword '{}' in object", name.text));
    if (auto near = grammar::nearest_keyword(name.text, kObjectWords))
      d.with_help(fmt::format("did you mean '{}'?", *near));
    d.with_help("write object { sphere { ... } } or object { Declared_Name }");
    throw StatementFailed{};
  }
  if (!s) {
    fail_undeclared(name);
  }
  if (s->kind == Kind::Invalid) throw StatementFailed{};
  if (s->kind == Kind::Unsupported) {
    const Unsupported& u = std::get<Boxed<Unsupported>>(s->value);
    if (!unsupported) {
      unsupported = u;
      unsupported->trail.push_back({name.range, fmt::format("'{}' is used here", name.text)});
    }
    return std::nullopt;
  }
  if (s->kind != Kind::Object) {
    error(name.range, fmt::format("expected an object but '{}' is {}", name.text, kind_phrase(s->kind)))
        .with_note(s->declared, fmt::format("'{}' is declared here", name.text));
    throw StatementFailed{};
  }
  const auto& ptr = std::get<std::shared_ptr<const ObjectValue>>(s->value);
  if (!ptr) return std::nullopt;  // a declared degenerate triangle: its uses are dropped too
  return *ptr;
}

// The modifier words an object of this keyword takes, for messages.
std::span<const std::string_view> Interpreter::modifier_words(const Tok& keyword) {
  if (has_open_modifiers(keyword)) return kCylinderModifiers;
  const ShapeSyntax* syntax = find_shape_syntax(keyword.id);
  if (!syntax || syntax->modifiers.empty()) return kModifiers;
  // Each shape's own words after the common ones, made once (and before any other thread reads).
  static const std::unordered_map<uint16_t, std::vector<std::string_view>> kLists = [] {
    std::unordered_map<uint16_t, std::vector<std::string_view>> lists;
    for (const ShapeSyntax* s : all_shape_syntaxes()) {
      auto& words = lists[s->keyword];
      words.assign(std::begin(kModifiers), std::end(kModifiers));
      words.insert(words.end(), s->modifiers.begin(), s->modifiers.end());
    }
    return lists;
  }();
  return kLists.at(keyword.id);
}

bool Interpreter::read_object_modifiers(ObjectValue& o, const Tok& keyword, const Tok& open,
                                        std::optional<Unsupported>& unsupported) {
  const std::span<const std::string_view> allowed = modifier_words(keyword);
  bool failed = false;
  bool done = false;
  while (!done) {
    const Tok t = peek();
    if (t.is_punct('}')) {
      skip();
      return !failed;
    }
    if (t.is_end()) fail_unclosed(open, keyword.text);
    item(failed, allowed, [&] { done = object_modifier(o, keyword, open, allowed, unsupported); });
  }
  return !failed;
}

// One modifier of an object at the read position; true when the rest of the object was passed
// over (a feature povc lacks).
bool Interpreter::object_modifier(ObjectValue& o, const Tok& keyword, const Tok& open,
                                  std::span<const std::string_view> allowed,
                                  std::optional<Unsupported>& unsupported) {
  {
    const Tok t = peek();
    if (auto x = read_transform_item()) {
      transform_object(o, *x);
      return false;
    }
    if (t.is(ast::TokenKind::Keyword)) {
      if (shape_modifier(o, keyword, unsupported)) return false;  // the shape's own (`sturm`, `open`)
      switch (t.id) {
        case kw("pigment"): {
          skip();
          const Tok open = open_block("pigment");
          surface_layer(o, t.range);
          read_pigment_body(open, o.texture.pigment, unsupported);
          return false;
        }
        case kw("finish"): {
          skip();
          const Tok open = open_block("finish");
          surface_layer(o, t.range);
          read_finish_body(open, o.texture.finish, unsupported);
          return false;
        }
        case kw("normal"): {
          skip();
          const Tok open = open_block("normal");
          surface_layer(o, t.range);
          read_normal_body(open, o.texture.normal, unsupported);
          return false;
        }
        case kw("texture"): {
          skip();
          const Tok open = open_block("texture");
          // A texture{} starts from the default texture, not from the object's: POV-Ray layers
          // it over the earlier one, which it hides unless it is transparent.
          TextureValue tex = default_texture_;
          read_texture_body(open, tex, unsupported);
          o.texture = o.has_texture ? lay(std::move(tex), o.texture, t.range, unsupported) : std::move(tex);
          o.has_texture = true;
          return false;
        }
        case kw("interior"): {
          skip();
          const Tok open = open_block("interior");
          read_interior_body(open, o.interior, unsupported);
          return false;
        }
        case kw("material"): {
          skip();
          const Tok open = open_block("material");
          read_material_body(open, o.texture, o.has_texture, o.interior, unsupported);
          return false;
        }
        case kw("no_shadow"):
          skip();
          o.no_shadow = true;
          return false;
        case kw("no_image"):
          skip();
          o.flags |= ir::kNoImage;
          return false;
        case kw("no_reflection"):
          skip();
          o.flags |= ir::kNoReflection;
          return false;
        case kw("double_illuminate"):
          skip();
          o.flags |= ir::kDoubleIlluminate;
          return false;
        case kw("inverse"):
          skip();
          o.inverse = !o.inverse;
          return false;
        case kw("clipped_by"):
          skip();
          read_clipped_by(o, unsupported);
          return false;
        case kw("bounded_by"):
          skip();
          read_bounded_by(o, unsupported);
          return false;
        case kw("open"): {
          if (!has_open_modifiers(keyword)) break;  // not allowed here: reported below
          skip();
          if (auto* c = std::get_if<ir::Cylinder>(&o.shape)) {
            c->open = true;
          } else if (auto* k = std::get_if<ir::Cone>(&o.shape)) {
            k->open = true;
          } else {
            warning(t.range, fmt::format("'open' has no effect on a {}", shape_name(o.shape)));
          }
          return false;
        }
        default: break;
      }
    }
    if (macro_item(t)) return false;  // modifiers (a texture, transforms ...), read as if written here
    return other_item(Context::Object, keyword.text, allowed, unsupported, &open);
  }
}

// An item keyword that the block's reader does not read itself: a later feature (recorded,
// and the rest of the block passed over: true), an item passed over, or an error.
bool Interpreter::other_item(Context context, std::string_view block,
                             std::span<const std::string_view> allowed,
                             std::optional<Unsupported>& unsupported, const Tok* open) {
  const Tok t = peek();
  if (t.is(ast::TokenKind::Keyword)) {
    if (const Feature* f = find_feature(context, t.id)) {
      skip();
      if (f->passed_over) {
        switch (f->arg) {
          case ItemArg::None: break;
          case ItemArg::OptionalFloat:
            if (optional_float_follows()) read_float("a value");
            break;
          case ItemArg::Float: read_float({"a value after '{}'", t.text}); break;
          case ItemArg::Vector: read_numeric({"a value after '{}'", t.text}); break;
          case ItemArg::Block:
            if (at_punct('{')) skip_balanced();
            break;
          case ItemArg::Word: skip(); break;
        }
        return false;
      }
      if (!unsupported) unsupported = Unsupported{std::string(f->what), t.range, {}};
      skip_block_rest();
      return true;
    }
  }
  // Not POV-Ray here either: a slip.
  std::string message, help;
  auto allowed_list = [&] {
    std::string list;
    for (auto k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
    return fmt::format("allowed here: {}", list);
  };
  if (t.is(ast::TokenKind::Keyword)) {
    if (std::find(allowed.begin(), allowed.end(), t.text) != allowed.end()) {
      message = fmt::format("unexpected '{}' in {}", t.text, block);
    } else if (std::string hint = belongs_hint(t.text); !hint.empty()) {
      message = fmt::format("'{}' is not allowed in {}", t.text, block);
      help = std::move(hint);
    } else if (auto k = grammar::nearest_keyword(t.text, allowed)) {
      message = fmt::format("unknown keyword '{}' in {}", t.text, block);
      help = fmt::format("did you mean '{}'?", *k);
    } else {
      message = fmt::format("'{}' is not allowed in {}", t.text, block);
    }
  } else if (t.is(ast::TokenKind::Identifier)) {
    const Symbol* s = symbols_.find(t.text);
    if (auto k = grammar::nearest_keyword(t.text, allowed); k && !s) {
      message = fmt::format("unknown keyword '{}' in {}", t.text, block);
      help = fmt::format("did you mean '{}'?", *k);
    } else if (auto any = grammar::nearest_keyword(t.text, grammar::all_keywords());
               any && !s && find_feature(context, *grammar::find_keyword(*any))) {
      message = fmt::format("unknown keyword '{}' in {}", t.text, block);
      help = fmt::format("did you mean '{}'? (povc does not support it yet)", *any);
    } else if (s) {
      message = fmt::format("'{}' ({}) cannot stand here in {}", t.text, kind_phrase(s->kind), block);
      help = allowed_list();
    } else {
      message = fmt::format("unknown keyword '{}' in {}", t.text, block);
      help = allowed_list();
    }
  } else {
    message = fmt::format("unexpected {} in {}: expected '}}' to close the {}", describe(t), block, block);
  }
  Diagnostic& d = error(t.range, message);
  if (!help.empty()) d.with_help(help);
  // A statement's keyword inside a block: most likely the block's '}' is missing.
  if (open && t.is(ast::TokenKind::Keyword) &&
      std::find(std::begin(kStatementStarts), std::end(kStatementStarts), t.text) !=
          std::end(kStatementStarts)) {
    d.with_note(open->range, fmt::format("the {} was opened here", block));
    throw BlockLeftOpen{};
  }
  throw StatementFailed{};
}

// A modifier only the object's shape takes (torus's `sturm`), read into a changed copy of it;
// also after `object { NAME`, as POV-Ray reads it.
bool Interpreter::shape_modifier(ObjectValue& o, const Tok& keyword,
                                 std::optional<Unsupported>& unsupported) {
  const auto* model = std::get_if<ir::ModelRef>(&o.shape);
  if (!model || !*model) return false;
  // In `object { NAME sturm }` the word is the named shape's.
  const std::optional<uint16_t> shape_keyword = grammar::find_keyword((*model)->keyword());
  const ShapeSyntax* syntax = find_shape_syntax(shape_keyword ? *shape_keyword : keyword.id);
  if (!syntax) return false;
  const Tok t = peek();
  if (std::find(syntax->modifiers.begin(), syntax->modifiers.end(), t.text) == syntax->modifiers.end())
    return false;
  ShapeReader reader(*this, keyword, syntax->help, unsupported);
  ir::ModelRef changed = syntax->modify(reader, **model);
  if (changed) o.shape = std::move(changed);
  return true;
}

std::string Interpreter::belongs_hint(std::string_view w) {
  constexpr std::string_view kFinish[] = {"ambient",  "diffuse",   "brilliance", "phong",      "phong_size",
                                          "specular", "roughness", "metallic",   "reflection", "refraction"};
  constexpr std::string_view kColour[] = {"color", "colour", "rgb",  "rgbf",   "rgbt",    "rgbft",
                                          "red",   "green",  "blue", "filter", "transmit"};
  auto in = [&](auto& list) { return std::find(std::begin(list), std::end(list), w) != std::end(list); };
  if (in(kFinish)) return fmt::format("'{}' is a finish item: write it inside finish {{ ... }}", w);
  if (in(kColour)) return "colours go inside pigment { ... }, as in pigment { color rgb <1, 0, 0> }";
  if (in(kModifiers)) return fmt::format("'{}' modifies an object: write it inside the object's braces", w);
  if (w == "open") return "'open' applies only to a cylinder or a cone";
  if (in(kStatementStarts))
    return fmt::format("'{}' starts a statement of its own: close this block first", w);
  return {};
}

// ---- transforms --------------------------------------------------------------------------------

std::optional<Xform> Interpreter::read_transform_item() {
  const Tok t = peek();
  if (!t.is(ast::TokenKind::Keyword)) return std::nullopt;
  switch (t.id) {
    case kw("translate"): {
      skip();
      const Tok v = peek();
      const Vec3 d = read_vector("a value after 'translate'");
      if (!finite(d)) fail(v.range, "this translation is not finite");
      return translation(d);
    }
    case kw("rotate"): {
      skip();
      const Tok v = peek();
      const Vec3 d = read_vector("a value after 'rotate'");
      if (!finite(d)) fail(v.range, "this rotation is not finite");
      return rotation(d);
    }
    case kw("scale"): {
      skip();
      const Tok v = peek();
      Vec3 s = read_vector("a value after 'scale'");
      const SourceRange where{v.range.file, v.range.begin, last_range_.end};
      if (!finite(s)) fail(where, "this scale is not finite");
      for (int i = 0; i < 3; ++i) {
        if (s[i] == 0) {
          warning(where, fmt::format("scaling {} by 0; changed to 1, as POV-Ray does", "xyz"[i]));
          s[i] = 1;
        }
      }
      return scaling(s);
    }
    case kw("matrix"): {
      skip();
      const Tok open =
          expect_punct('<', "expected the 12 numbers of a matrix, written <m00, m01, m02, ..., m32>");
      std::array<double, 12> m{};
      for (size_t i = 0; i < 12; ++i) {
        m[i] = read_float("a number of the matrix");
        if (i < 11) {
          if (at_punct('>'))
            fail(peek().range, fmt::format("a matrix needs 12 numbers but this one has {}", i + 1));
          expect_punct(',', "expected ',' between the numbers of the matrix");
        }
      }
      if (at_punct(',')) fail(peek().range, "a matrix needs 12 numbers but this one has more");
      const Tok close = expect_punct('>', "expected '>' after the 12 numbers of the matrix");
      const SourceRange where{open.range.file, open.range.begin, close.range.end};
      // A column that maps everything to 0 is changed to scale by 1, as POV-Ray does.
      for (size_t col = 0; col < 3; ++col) {
        if (std::fabs(m[col]) < 1e-10 && std::fabs(m[3 + col]) < 1e-10 && std::fabs(m[6 + col]) < 1e-10) {
          warning(where, fmt::format("matrix column {} scales by 0; m{}{} changed to 1, as POV-Ray does", col,
                                     col, col));
          m[col * 3 + col] = 1;
        }
      }
      auto x = from_matrix(m);
      // Made from a value povc could not compute (a stand-in): the feature is what gets reported.
      if (!x && unsupported_pending()) return Xform{};
      if (!x) fail(where, "this matrix is singular (it has no inverse)");
      return x;
    }
    case kw("transform"): {
      skip();
      return read_transform_block();
    }
    default: return std::nullopt;
  }
}

Xform Interpreter::read_transform_block() {
  const Tok t = peek();
  if (t.is(ast::TokenKind::Identifier)) {
    skip();
    Symbol* s = symbols_.find(t.text);
    if (s && s->kind == Kind::Unsupported)
      fail_unsupported_use(t.range, t.text, std::get<Boxed<Unsupported>>(s->value));
    if (!s || s->kind != Kind::Transform) {
      fail(t.range, s ? fmt::format("expected a transform but '{}' is {}", t.text, kind_phrase(s->kind))
                      : fmt::format("undeclared identifier '{}'", t.text));
    }
    return std::get<Boxed<Xform>>(s->value);
  }
  expect_punct('{', "expected '{' or the name of a declared transform after 'transform'");
  Xform x;
  for (;;) {
    const Tok n = peek();
    if (n.is_punct('}')) {
      skip();
      return x;
    }
    if (auto item = read_transform_item()) {
      x = then(x, *item);
    } else if (n.is_kw(kw("inverse"))) {
      skip();
      std::swap(x.to_world, x.to_local);
    } else if (n.is(ast::TokenKind::Identifier)) {
      skip();
      Symbol* s = symbols_.find(n.text);
      if (s && s->kind == Kind::Unsupported)
        fail_unsupported_use(n.range, n.text, std::get<Boxed<Unsupported>>(s->value));
      if (!s || s->kind != Kind::Transform) {
        fail(n.range, s ? fmt::format("expected a transform but '{}' is {}", n.text, kind_phrase(s->kind))
                        : fmt::format("undeclared identifier '{}'", n.text));
      }
      x = then(x, std::get<Boxed<Xform>>(s->value));
    } else {
      fail_expected("expected translate, rotate, scale, matrix, inverse or '}' in a transform");
    }
  }
}

}  // namespace povc::lower
