// The built-in functions of expressions: their arguments read from the token stream, their
// values computed by lower/builtins (POV-Ray 3.7.0.10's results), errors at the call.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "grammar/keywords.h"
#include "lower/files.h"
#include "lower/interp.h"
#include "lower/scene_builder.h"
#include "trace/primitive.h"
#include "trace/world.h"

namespace povc::lower {

using grammar::kw;

namespace {

enum class Arg { Float, Vector, String, Any, Name, Object };

struct Signature {
  uint16_t id;
  std::vector<Arg> args;
  bool variadic = false;  // the last argument repeats (min, max, concat, bitwise_*)
};

// The functions' argument kinds. Variadic ones give their repeated argument last.
const std::vector<Signature>& signatures() {
  using A = Arg;
  static const std::vector<Signature> table = {
      {kw("abs"), {A::Float}},
      {kw("acos"), {A::Float}},
      {kw("acosh"), {A::Float}},
      {kw("asin"), {A::Float}},
      {kw("asinh"), {A::Float}},
      {kw("atan"), {A::Float}},
      {kw("atan2"), {A::Float, A::Float}},
      {kw("atanh"), {A::Float}},
      {kw("ceil"), {A::Float}},
      {kw("cos"), {A::Float}},
      {kw("cosh"), {A::Float}},
      {kw("degrees"), {A::Float}},
      {kw("div"), {A::Float, A::Float}},
      {kw("exp"), {A::Float}},
      {kw("floor"), {A::Float}},
      {kw("int"), {A::Float}},
      {kw("ln"), {A::Float}},
      {kw("log"), {A::Float}},
      {kw("mod"), {A::Float, A::Float}},
      {kw("pow"), {A::Float, A::Float}},
      {kw("radians"), {A::Float}},
      {kw("sin"), {A::Float}},
      {kw("sinh"), {A::Float}},
      {kw("sqrt"), {A::Float}},
      {kw("tan"), {A::Float}},
      {kw("tanh"), {A::Float}},
      {kw("max"), {A::Float, A::Float}, true},
      {kw("min"), {A::Float, A::Float}, true},
      {kw("bitwise_and"), {A::Float, A::Float}, true},
      {kw("bitwise_or"), {A::Float, A::Float}, true},
      {kw("bitwise_xor"), {A::Float, A::Float}, true},
      {kw("select"), {A::Float, A::Float, A::Float}},
      {kw("seed"), {A::Float}},
      {kw("rand"), {A::Float}},
      {kw("asc"), {A::String}},
      {kw("strlen"), {A::String}},
      {kw("val"), {A::String}},
      {kw("strcmp"), {A::String, A::String}},
      {kw("file_exists"), {A::String}},
      {kw("str"), {A::Float, A::Float, A::Float}},
      {kw("vstr"), {A::Float, A::Vector, A::String, A::Float, A::Float}},
      {kw("concat"), {A::String, A::String}, true},
      {kw("chr"), {A::Float}},
      {kw("strupr"), {A::String}},
      {kw("strlwr"), {A::String}},
      {kw("substr"), {A::String, A::Float, A::Float}},
      {kw("datetime"), {A::Float}},
      {kw("vdot"), {A::Vector, A::Vector}},
      {kw("vlength"), {A::Vector}},
      {kw("vcross"), {A::Vector, A::Vector}},
      {kw("vnormalize"), {A::Vector}},
      {kw("vrotate"), {A::Vector, A::Vector}},
      {kw("vaxis_rotate"), {A::Vector, A::Vector, A::Float}},
      {kw("vturbulence"), {A::Float, A::Float, A::Float, A::Vector}},
      {kw("defined"), {A::Name}},
      {kw("dimensions"), {A::Name}},
      {kw("dimension_size"), {A::Name, A::Float}},
      {kw("min_extent"), {A::Object}},
      {kw("max_extent"), {A::Object}},
      {kw("inside"), {A::Object, A::Vector}},
      {kw("trace"), {A::Object, A::Vector, A::Vector, A::Name}},  // the normal's name is optional
  };
  return table;
}

// The signatures by keyword id: every call and every "can this start an expression" asks.
const Signature* find_signature(uint16_t id) {
  static const std::vector<const Signature*> by_id = [] {
    std::vector<const Signature*> table(grammar::kKeywordCount, nullptr);
    for (const Signature& s : signatures()) table[s.id] = &s;
    return table;
  }();
  return id < by_id.size() ? by_id[id] : nullptr;
}

// trace(Object, A, B): where the ray from A along B first meets the object, and the normal there
// (outward, not turned to face the ray); <0, 0, 0> and <0, 0, 0> when it misses.
Vec3 trace_ray(const trace::Primitive& p, const trace::SmoothNormals& smooth, const Vec3& from,
               const Vec3& along, Vec3& normal) {
  normal = Vec3(0.0);
  const double length = glm::length(along);
  if (!(length > 0) || !std::isfinite(length)) return Vec3(0.0);
  const trace::Ray ray{from, along / length};
  trace::ShapeHit hit;
  if (!trace::intersect(p, ray, trace::kMinHitDistance, trace::kMaxDistance, hit)) return Vec3(0.0);
  normal = trace::world_normal(p, ray, hit, &smooth);
  return ray.at(hit.t);
}

}  // namespace

bool is_function_keyword(uint16_t id) { return find_signature(id) != nullptr; }

std::string Interpreter::function_suggestion(std::string_view name) {
  std::vector<std::string> names;
  for (const Signature& s : signatures()) names.emplace_back(grammar::keyword_text(s.id));
  const std::string near = nearest_name(name, names);
  if (!near.empty()) return fmt::format("did you mean '{}'?", near);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return fmt::format("the functions are {}", list);
}

Interpreter::Expr Interpreter::builtin_call(const Tok& name) {
  const Signature* sig = find_signature(name.id);
  if (!sig) {
    fail(name.range, fmt::format("expected an expression but found '{}'", name.text),
         grammar::find_keyword(name.text) ? "" : "");
  }
  const Tok open = peek();
  if (!open.is_punct('(')) fail_expected({"expected '(' after the function name '{}'", name.text});
  skip();

  // The arguments, each read as its kind wants.
  std::vector<ArgValue> args;
  args.reserve(4);
  const std::vector<Arg>& kinds = sig->args;
  auto kind_at = [&](size_t i) { return i < kinds.size() ? kinds[i] : kinds.back(); };
  if (!at_punct(')')) {
    for (;;) {
      const Arg k = kind_at(args.size());
      ArgValue a;
      if (k == Arg::Name) {
        const Tok n = next();
        if (!n.is(ast::TokenKind::Identifier) && !n.is(ast::TokenKind::Keyword))
          fail(n.range, fmt::format("expected a name in '{}(...)' but found {}", name.text, describe(n)));
        a.name = std::string(n.text);
        a.e.range = n.range;
        a.symbol = n.is(ast::TokenKind::Identifier) ? symbols_.find(n.text) : nullptr;
        if (a.symbol && a.symbol->kind == Kind::Array && at_punct('[') && name.id == kw("defined")) {
          // defined(A[i]): whether that element is set.
          ArrayValue& arr = *std::get<std::shared_ptr<ArrayValue>>(a.symbol->value);
          size_t index = 0;
          bool in_range = true;
          for (size_t dim = 0; dim < arr.sizes.size() && at_punct('['); ++dim) {
            skip();
            const int i = builtins::to_int(read_float("an array index (a float)"));
            expect_punct(']', "expected ']' after the array index");
            in_range = in_range && i >= 0 && i < arr.sizes[dim];
            index = index * static_cast<size_t>(arr.sizes[dim]) + static_cast<size_t>(std::max(i, 0));
          }
          a.symbol = in_range && index < arr.elements.size() ? arr.elements[index].get() : nullptr;
        }
      } else if (k == Arg::Object) {
        const Tok n = peek();
        std::optional<Unsupported> u;
        if (n.is(ast::TokenKind::Identifier)) {
          skip();
          a.name = std::string(n.text);
          a.symbol = symbols_.find(n.text);
          if (!a.symbol) fail(n.range, fmt::format("undeclared identifier '{}'", n.text));
        } else {
          fail(n.range, fmt::format("'{}' needs a declared object's name", name.text));
        }
        a.e.range = n.range;
      } else {
        a.e = full_expression();
        if (a.e.other)
          fail_other(a.e, k == Arg::String ? "a string" : k == Arg::Vector ? "a vector" : "a float");
        if (k == Arg::String && !a.e.is_string)
          fail(a.e.range, fmt::format("argument {} of '{}' must be a string", args.size() + 1, name.text));
        if ((k == Arg::Float || k == Arg::Vector) && a.e.is_string)
          fail(a.e.range, fmt::format("argument {} of '{}' must be a {}, not a string", args.size() + 1,
                                      name.text, k == Arg::Float ? "float" : "vector"));
        if (k == Arg::Float && a.e.num.kind != NumKind::Float)
          fail(a.e.range, fmt::format("argument {} of '{}' must be a float, not {}", args.size() + 1,
                                      name.text, a.e.num.kind == NumKind::Vector ? "a vector" : "a colour"));
      }
      args.push_back(std::move(a));
      // POV-Ray takes the arguments without their commas too.
      if (!accept_punct(',') && (at_punct(')') || !starts_expression(peek()))) break;
    }
  }
  const Tok close = expect_closing(')', open, {"expected ',' or ')' after an argument of '{}'", name.text});
  const SourceRange where{name.range.file, name.range.begin, close.range.end};
  const size_t n = args.size();
  const bool optional_last = name.id == kw("select") || name.id == kw("datetime");
  const size_t max_args = sig->variadic ? SIZE_MAX : kinds.size() + (optional_last ? 1 : 0);
  // min, max and concat take one argument too in POV-Ray 3.7.0.10 (its manual says two).
  const size_t min_args = name.id == kw("max") || name.id == kw("min") || name.id == kw("concat") ? 1
                          : name.id == kw("trace")                                                ? 3
                                                   : kinds.size();
  if (n < min_args || n > max_args) {
    fail(where, fmt::format("'{}' takes {}{} argument{} but {} {} given", name.text,
                            sig->variadic ? "at least " : "", min_args, min_args == 1 ? "" : "s", n,
                            n == 1 ? "was" : "were"));
  }
  Expr out = apply_builtin(name, args, where);
  if (recording_) {
    if (out.is_string) {
      record_unusable();
    } else {
      record_call(name, args, where);
    }
  }
  return out;
}

// A function of numbers only: the replay of a recorded call (lower/expr_cache.cpp) comes here
// straight from its stack of values.
std::optional<Value> Interpreter::numeric_builtin(uint16_t id, std::span<const Value> args,
                                                  std::span<const SourceRange> ranges, SourceRange where) {
  const size_t n = args.size();
  auto f = [&](size_t i) { return args[i].c[0]; };
  auto v3 = [&](size_t i) { return to_vector(args[i], ranges[i]); };
  auto floats = [&] {
    std::vector<double> out;
    for (const Value& a : args) out.push_back(a.c[0]);
    return out;
  };
  auto number = [](double v) { return Value::of_float(v); };
  auto vector = [](const Vec3& v) { return Value::of_vec3(v); };
  // A result with POV-Ray's error or warning, reported at the call.
  auto checked = [&](auto result) {
    if (!result.ok()) fail(where, result.error);
    if (!result.warning.empty()) warning(where, result.warning);
    return result.value;
  };

  switch (id) {
    case kw("abs"): return number(builtins::abs(f(0)));
    case kw("acos"): return number(checked(builtins::acos(f(0))));
    case kw("acosh"): return number(builtins::acosh(f(0)));
    case kw("asin"): return number(checked(builtins::asin(f(0))));
    case kw("asinh"): return number(builtins::asinh(f(0)));
    case kw("atan"): return number(builtins::atan(f(0)));
    case kw("atan2"): return number(checked(builtins::atan2(f(0), f(1))));
    case kw("atanh"): return number(builtins::atanh(f(0)));
    case kw("ceil"): return number(builtins::ceil(f(0)));
    case kw("cos"): return number(builtins::cos(f(0)));
    case kw("cosh"): return number(builtins::cosh(f(0)));
    case kw("degrees"): return number(builtins::degrees(f(0)));
    case kw("div"): return number(builtins::div(f(0), f(1)));
    case kw("exp"): return number(builtins::exp(f(0)));
    case kw("floor"): return number(builtins::floor(f(0)));
    case kw("int"): return number(builtins::int_part(f(0)));
    case kw("ln"): return number(checked(builtins::ln(f(0))));
    case kw("log"): return number(checked(builtins::log(f(0))));
    case kw("mod"): return number(builtins::mod(f(0), f(1)));
    case kw("pow"): return number(checked(builtins::pow(f(0), f(1))));
    case kw("radians"): return number(builtins::radians(f(0)));
    case kw("sin"): return number(builtins::sin(f(0)));
    case kw("sinh"): return number(builtins::sinh(f(0)));
    case kw("sqrt"): return number(checked(builtins::sqrt(f(0))));
    case kw("tan"): return number(builtins::tan(f(0)));
    case kw("tanh"): return number(builtins::tanh(f(0)));
    case kw("max"): return number(builtins::max(floats()));
    case kw("min"): return number(builtins::min(floats()));
    case kw("bitwise_and"): return number(builtins::bitwise_and(floats()));
    case kw("bitwise_or"): return number(builtins::bitwise_or(floats()));
    case kw("bitwise_xor"): return number(builtins::bitwise_xor(floats()));
    case kw("select"):
      return number(n == 3 ? builtins::select(f(0), f(1), f(2)) : builtins::select(f(0), f(1), f(2), f(3)));
    case kw("seed"): return number(random_.seed(f(0)));
    case kw("rand"): return number(checked(random_.rand(f(0))));
    case kw("vdot"): return number(builtins::vdot(v3(0), v3(1)));
    case kw("vlength"): return number(builtins::vlength(v3(0)));
    case kw("vcross"): return vector(builtins::vcross(v3(0), v3(1)));
    case kw("vnormalize"): return vector(checked(builtins::vnormalize(v3(0))));
    case kw("vrotate"): return vector(builtins::vrotate(v3(0), v3(1)));
    case kw("vaxis_rotate"): return vector(builtins::vaxis_rotate(v3(0), v3(1), f(2)));
    case kw("vturbulence"): return vector(builtins::vturbulence(f(0), f(1), f(2), v3(3)));
    default: return std::nullopt;
  }
}

namespace {
// POV-Ray gives the box of an unbounded object as +-1e10 (half its BOUND_HUGE) on every axis.
Vec3 pov_extent(Vec3 v) {
  for (int i = 0; i < 3; ++i)
    if (std::isinf(v[i])) v[i] = v[i] < 0 ? -1e10 : 1e10;
  return v;
}
}  // namespace

Interpreter::Expr Interpreter::apply_builtin(const Tok& name, std::span<const ArgValue> args,
                                             SourceRange where) {
  const size_t n = args.size();

  auto f = [&](size_t i) { return args[i].e.num.c[0]; };
  auto v3 = [&](size_t i) { return to_vector(args[i].e.num, args[i].e.range); };
  // Each result below is returned moved: an Expr holds a string.
  Expr out;
  out.range = where;
  auto number = [&](double v) {
    out.num = Value::of_float(v);
    return std::move(out);
  };
  auto vector = [&](const Vec3& v) {
    out.num = Value::of_vec3(v);
    return std::move(out);
  };
  auto text = [&](std::string s) {
    out.is_string = true;
    out.str = std::move(s);
    return std::move(out);
  };
  // A result with POV-Ray's error or warning, reported at the call.
  auto checked = [&](auto result) {
    if (!result.ok()) fail(where, result.error);
    if (!result.warning.empty()) warning(where, result.warning);
    return result.value;
  };

  switch (name.id) {
    case kw("asc"): return number(builtins::asc(args[0].e.str));
    case kw("strlen"): return number(builtins::strlen(args[0].e.str));
    case kw("val"): return number(builtins::val(args[0].e.str));
    case kw("strcmp"): return number(builtins::strcmp(args[0].e.str, args[1].e.str));
    case kw("file_exists"): {
      std::vector<std::filesystem::path> tried;
      const std::string& scene = diags_.file(frames_.back().file->file).path();
      return number(find_include(builtins::to_c_string(args[0].e.str), scene, options_, tried) ? 1 : 0);
    }
    case kw("str"): return text(builtins::str(f(0), f(1), f(2)));
    case kw("vstr"): {
      const Value& v = args[1].e.num;
      return text(checked(builtins::vstr(f(0), v.c, v.size, args[2].e.str, f(3), f(4))));
    }
    case kw("concat"): {
      std::vector<std::string> parts;
      for (const ArgValue& a : args) parts.push_back(a.e.str);
      return text(builtins::concat(parts));
    }
    case kw("chr"): return text(checked(builtins::chr(f(0))));
    case kw("strupr"): return text(checked(builtins::strupr(args[0].e.str)));
    case kw("strlwr"): return text(checked(builtins::strlwr(args[0].e.str)));
    case kw("substr"): return text(checked(builtins::substr(args[0].e.str, f(1), f(2))));
    case kw("datetime"): {
      if (n == 2 && !args[1].e.is_string)
        fail(args[1].e.range, "the format of datetime(...) must be a string");
      return text(checked(n == 2 ? builtins::datetime(f(0), args[1].e.str) : builtins::datetime(f(0))));
    }
    case kw("defined"): return number(args[0].symbol != nullptr);
    case kw("dimensions"):
    case kw("dimension_size"): {
      Symbol* s = args[0].symbol;
      if (!s || s->kind != Kind::Array)
        fail(args[0].e.range, fmt::format("'{}' needs an array, and '{}' is {}", name.text, args[0].name,
                                          s ? kind_phrase(s->kind) : "not declared"));
      const ArrayValue& a = *std::get<std::shared_ptr<ArrayValue>>(s->value);
      if (name.id == kw("dimensions")) return number(static_cast<double>(a.sizes.size()));
      const int d = builtins::to_int(f(1));
      if (d < 1 || d > static_cast<int>(a.sizes.size()))
        fail(args[1].e.range, fmt::format("'{}' has {} dimension{}, not {}", args[0].name, a.sizes.size(),
                                          a.sizes.size() == 1 ? "" : "s", d));
      return number(a.sizes[static_cast<size_t>(d - 1)]);
    }
    case kw("min_extent"):
    case kw("max_extent"):
    case kw("inside"):
    case kw("trace"): {
      Symbol* s = args[0].symbol;
      if (s->kind == Kind::Unsupported) {
        // Not passed on to the declaration: what these give steers the scene's loops and
        // conditions (and trace sets a normal), so no stand-in value will do.
        fail_unsupported_use(args[0].e.range, args[0].name, std::get<Boxed<Unsupported>>(s->value));
      }
      if (s->kind != Kind::Object)
        fail(args[0].e.range, fmt::format("'{}' needs an object, and '{}' is {}", name.text, args[0].name,
                                          kind_phrase(s->kind)));
      const auto& obj = std::get<std::shared_ptr<const ObjectValue>>(s->value);
      if (obj->csg || obj->clips || obj->bounds) {
        out.num = csg_query(name, *object_world(obj), n >= 2 ? v3(1) : Vec3(0.0), n >= 3 ? v3(2) : Vec3(0.0),
                            n == 4 ? &args[3] : nullptr);
        return out;
      }
      ir::Object o;
      o.shape = obj->shape;
      o.transform = ir::Transform{false, obj->transform.to_world, obj->transform.to_local};
      if (name.id == kw("min_extent") || name.id == kw("max_extent")) {
        const ir::Aabb box = ir::world_bounds(o);
        return vector(pov_extent(name.id == kw("min_extent") ? box.lo : box.hi));
      }
      // The tracer's own shapes answer, as POV-Ray's answer with its renderer's.
      trace::SmoothNormals smooth;
      const trace::Primitive p = trace::make_primitive(o, 0, &smooth);
      if (name.id == kw("inside")) return number(trace::inside(p, v3(1)) ? 1 : 0);
      Vec3 normal(0.0);
      const Vec3 point = trace_ray(p, smooth, v3(1), v3(2), normal);
      if (n == 4) {
        Symbol* target = args[3].symbol;
        if (!target) {
          fail(args[3].e.range, fmt::format("undeclared identifier '{}'", args[3].name),
               "trace(...) stores the normal in a name declared before, such as #declare N = <0, 0, 0>;");
        }
        target->kind = Kind::Vector;
        target->value = Value::of_vec3(normal);
      }
      return vector(point);
    }
    default: {
      call_values_.clear();
      call_ranges_.clear();
      for (const ArgValue& a : args) {
        call_values_.push_back(a.e.num);
        call_ranges_.push_back(a.e.range);
      }
      if (std::optional<Value> v = numeric_builtin(name.id, call_values_, call_ranges_, where)) {
        out.num = *v;
        return out;
      }
      fail(where, fmt::format("the function '{}' is not supported by povc yet", name.text));
    }
  }
}

// A CSG object in a scene of its own, as the tracer holds it; the last one asked for is kept,
// as scenes ask about one object many times in a loop.
struct Interpreter::ObjectWorld {
  std::shared_ptr<const ObjectValue> object;
  ir::Scene scene;
  std::unique_ptr<trace::World> world;
};

std::shared_ptr<Interpreter::ObjectWorld> Interpreter::object_world(const std::shared_ptr<const ObjectValue>& obj) {
  if (object_world_ && object_world_->object == obj) return object_world_;
  auto w = std::make_shared<ObjectWorld>();
  w->object = obj;
  SceneBuilder builder(options_);
  const InteriorValue none;
  // A declared object keeps its bounded_by (POV-Ray drops one only from an object of the scene).
  place(builder, *obj, Xform{}, Inherited{&default_texture_, &none, false, 0, nullptr, true}, false, false, 0, false);
  w->scene = builder.finish();
  w->world = std::make_unique<trace::World>(w->scene, 1);
  object_world_ = w;
  return w;
}

Value Interpreter::csg_query(const Tok& name, const ObjectWorld& w, const Vec3& a, const Vec3& b,
                             const ArgValue* normal_target) {
  if (name.id == kw("min_extent") || name.id == kw("max_extent")) {
    ir::Aabb box{Vec3(INFINITY), Vec3(-INFINITY)};
    for (uint32_t k = 0; k < w.scene.objects.size(); ++k) {
      if (w.scene.objects[k].part) continue;
      ir::Aabb b = ir::world_bounds(w.scene, k);
      // As in POV-Ray, a bounded object's box is its bounds' (the tracer's boxes keep the
      // object's own, which hold every point inside it).
      if (const auto* c = std::get_if<ir::Csg>(&w.scene.objects[k].shape))
        for (uint32_t j : c->bounds) {
          const ir::Aabb bb = ir::world_bounds(w.scene, j);
          b = {glm::max(b.lo, bb.lo), glm::min(b.hi, bb.hi)};
          b.hi = glm::max(b.hi, b.lo);
        }
      box = {glm::min(box.lo, b.lo), glm::max(box.hi, b.hi)};
    }
    if (w.scene.objects.empty()) box = {Vec3(0.0), Vec3(0.0)};
    return Value::of_vec3(pov_extent(name.id == kw("min_extent") ? box.lo : box.hi));
  }
  if (name.id == kw("inside")) return Value::of_float(w.world->containing(a).empty() ? 0 : 1);
  Vec3 point(0.0), normal(0.0);
  const double length = glm::length(b);
  if (length > 0 && std::isfinite(length)) {
    const trace::Ray ray{a, b / length};
    trace::SurfaceHit hit;
    trace::RenderStats stats;
    if (w.world->nearest(ray, trace::kMinHitDistance, trace::kMaxDistance, hit, stats)) {
      const trace::Hit h = w.world->record(ray, hit);
      point = h.point;
      normal = h.normal;
    }
  }
  if (normal_target) {
    Symbol* target = normal_target->symbol;
    if (!target) {
      fail(normal_target->e.range, fmt::format("undeclared identifier '{}'", normal_target->name),
           "trace(...) stores the normal in a name declared before, such as #declare N = <0, 0, 0>;");
    }
    target->kind = Kind::Vector;
    target->value = Value::of_vec3(normal);
  }
  return Value::of_vec3(point);
}

}  // namespace povc::lower
