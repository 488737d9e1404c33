// normal { PATTERN [amount] modifiers }: the surface normal patterns, read with POV-Ray 3.7's
// meaning (its Parse_Tnormal and Parse_Pattern): a declared normal may come first, the pattern
// and its optional amount (bump_size) next, then the modifiers. trace/normal.cpp renders them.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grammar/keywords.h"
#include "lower/features.h"
#include "lower/interp.h"
#include "trace/function.h"

namespace povc::lower {

using grammar::kw;

namespace {

constexpr std::string_view kNormalItems[] = {
    "normal_map", "bump_map", "image_pattern", "brick_size", "mortar",        "bumps",      "dents",        "wrinkles",  "ripples",
    "waves",      "quilted",    "bump_size",     "accuracy",   "slope_map",    "frequency", "phase",
    "turbulence", "octaves",    "omega",         "lambda",     "control0",     "control1",  "no_bump_scale",
    "ramp_wave",  "sine_wave",  "triangle_wave", "cubic_wave", "scallop_wave", "poly_wave", "noise_generator",
    "translate",  "rotate",     "scale",         "matrix",     "transform",  "form",      "metric",
    "offset",     "solid",      "exponent",      "interior",   "exterior"};

// POV-Ray's limit on a map's entries.
constexpr size_t kMaxSlopeEntries = 256;
// How deeply normal_maps may hold normal_maps.
constexpr int kMaxNormalNesting = 64;

// The normal-only patterns, with formulas of their own.
std::optional<ir::NormalKind> normal_only_kind(uint16_t id) {
  switch (id) {
    case kw("bumps"): return ir::NormalKind::Bumps;
    case kw("dents"): return ir::NormalKind::Dents;
    case kw("wrinkles"): return ir::NormalKind::Wrinkles;
    case kw("ripples"): return ir::NormalKind::Ripples;
    case kw("waves"): return ir::NormalKind::Waves;
    case kw("quilted"): return ir::NormalKind::Quilted;
    default: return std::nullopt;
  }
}

ir::Wave wave_keyword(uint16_t id) {
  switch (id) {
    case kw("triangle_wave"): return ir::Wave::Triangle;
    case kw("sine_wave"): return ir::Wave::Sine;
    case kw("scallop_wave"): return ir::Wave::Scallop;
    case kw("cubic_wave"): return ir::Wave::Cubic;
    case kw("poly_wave"): return ir::Wave::Poly;
    default: return ir::Wave::Ramp;
  }
}

bool is_list_pattern(ir::PatternKind k) {
  return k == ir::PatternKind::Checker || k == ir::PatternKind::Hexagon || k == ir::PatternKind::Brick;
}

}  // namespace

// The pattern keyword at `t`, with what it takes (gradient's vector) and the amount after it;
// false if `t` names no pattern a normal reads.
bool Interpreter::read_normal_pattern(const Tok& t, NormalValue& target,
                                      std::optional<Unsupported>& unsupported) {
  ir::Normal& nm = target.params;
  ir::Pattern& p = nm.pattern;
  if (const auto kind = normal_only_kind(t.id)) {
    skip();
    nm.kind = *kind;
    if (*kind == ir::NormalKind::Quilted) nm.control0 = nm.control1 = 1.0;
  } else if (t.is_kw(kw("function")) || t.is_kw(kw("pigment_pattern"))) {
    // A function's value (a pigment_pattern's: its pigment's grey), its slope tilting the normal.
    skip();
    std::shared_ptr<const ir::Function> f = read_pattern_function(t, unsupported);
    if (!f) {
      skip_block_rest();
      return false;
    }
    nm.kind = ir::NormalKind::Slope;
    p.kind = ir::PatternKind::Function;
    p.function = std::move(f);
  } else if (t.is_kw(kw("bump_map"))) {
    skip();
    nm.kind = ir::NormalKind::BumpMap;
    p.frequency = 0;
    p.image = read_image_block(ImageBlock::Bump, &nm.amount, unsupported);
    if (!p.image) {
      skip_block_rest();
      return false;
    }
  } else if (t.is_kw(kw("image_map"))) {
    fail(t.range, "image_map is a pigment: a normal takes bump_map { ... } or image_pattern { ... }");
  } else if (const auto pigment = pigment_pattern_kind(t)) {
    // average takes a normal_map of its own kind: not read by povc yet.
    if (t.id == kw("average")) {
      if (!unsupported)
        unsupported = Unsupported{fmt::format("pattern '{}' in a normal", t.text), t.range, {}};
      skip_block_rest();
      return false;
    }
    skip();
    nm.kind = ir::NormalKind::Slope;
    p.kind = *pigment;
    if (is_list_pattern(*pigment) && !read_normal_list(t, *pigment, target, unsupported)) return false;
    if (*pigment == ir::PatternKind::Marble || *pigment == ir::PatternKind::Wood) p.wave = ir::Wave::Triangle;
    if (*pigment == ir::PatternKind::Agate) p.has_turbulence = true;
    if (*pigment == ir::PatternKind::ImagePattern) {
      p.frequency = 0;
      p.image = read_image_block(ImageBlock::Pattern, nullptr, unsupported);
      if (!p.image) {
        skip_block_rest();
        return false;
      }
    }
    read_pattern_arguments(t, p);
  } else {
    return false;
  }
  target.has_pattern = true;
  accept_punct(',');
  if (optional_float_follows()) nm.amount = read_float("the normal's amount (a float)");
  return true;
}

// A list pattern's normals, `normal { ... }` each (checker and brick take 2, hexagon 3), at the
// values 0, 1, 2 the pattern gives; false if one used a feature povc lacks.
bool Interpreter::read_normal_list(const Tok& word, ir::PatternKind kind, NormalValue& target,
                                   std::optional<Unsupported>& unsupported) {
  const int count = kind == ir::PatternKind::Hexagon ? 3 : 2;
  std::vector<NormalValue::Entry> list;
  while (static_cast<int>(list.size()) < count && peek().is_kw(kw("normal"))) {
    skip();
    const Tok open = open_block("normal");
    NormalValue::Entry e{static_cast<double>(list.size()), default_texture_.normal};
    const bool had = unsupported.has_value();
    read_normal_body(open, e.normal, unsupported);
    if (!had && unsupported) {
      skip_block_rest();
      return false;
    }
    list.push_back(std::move(e));
    accept_punct(',');
  }
  if (static_cast<int>(list.size()) < count) {
    // POV-Ray then reads the pattern's default colour map as a slope map: not built.
    if (!unsupported)
      unsupported = Unsupported{fmt::format("'{}' in a normal without its {} normals", word.text, count), word.range, {}};
    skip_block_rest();
    return false;
  }
  target.map = std::move(list);
  return true;
}

// `normal_map { [v NORMAL_BODY] ... }`, after the keyword.
bool Interpreter::read_normal_map(std::vector<NormalValue::Entry>& map,
                                  std::optional<Unsupported>& unsupported) {
  const Tok open = open_block("normal_map");
  std::vector<NormalValue::Entry> out;
  for (;;) {
    const Tok t = peek();
    if (t.is_punct('}')) {
      skip();
      break;
    }
    if (t.is_end()) fail_unclosed(open, "normal_map");
    const Tok bracket =
        expect_punct('[', "expected '[' to start an entry of the normal_map, or '}' to close it");
    NormalValue::Entry e;
    e.value = read_float("the entry's value (a float)");
    accept_punct(',');
    e.normal = default_texture_.normal;
    const bool had = unsupported.has_value();
    read_normal_body(bracket, e.normal, unsupported, false, ']');
    if (!had && unsupported) {
      skip_block_rest();  // the entry's rest and the map's '}' are passed over: now the normal's
      return false;
    }
    out.push_back(std::move(e));
    if (out.size() > kMaxSlopeEntries)
      fail(t.range, fmt::format("a normal_map holds at most {} entries", kMaxSlopeEntries));
  }
  if (out.empty()) fail(open.range, "a normal_map needs at least one entry");
  map = std::move(out);
  return true;
}

// `slope_map { [v <height, slope>] ... }`, after the keyword.
void Interpreter::read_slope_map(std::vector<ir::SlopeMapEntry>& map) {
  const Tok open = open_block("slope_map");
  std::vector<ir::SlopeMapEntry> out;
  for (;;) {
    const Tok t = peek();
    if (t.is_punct('}')) {
      skip();
      break;
    }
    if (t.is_end()) fail_unclosed(open, "slope_map");
    expect_punct('[', "expected '[' to start an entry of the slope_map, or '}' to close it");
    ir::SlopeMapEntry e;
    e.value = read_float("the entry's value (a float)");
    accept_punct(',');
    const Value hs = read_numeric({"the entry's height and slope (a vector <height, slope>)"});
    e.height = hs.c[0];
    e.slope = hs.kind == NumKind::Float ? hs.c[0] : hs.c[1];
    expect_punct(']', "expected ']' to close the slope_map's entry");
    out.push_back(e);
    if (out.size() > kMaxSlopeEntries)
      fail(t.range, fmt::format("a slope_map holds at most {} entries", kMaxSlopeEntries));
  }
  if (out.empty()) fail(open.range, "a slope_map needs at least one entry");
  map = std::move(out);
}

// One modifier of a normal at `t` (already known to be a keyword); false if it is none.
bool Interpreter::read_normal_modifier(const Tok& t, NormalValue& target) {
  ir::Normal& nm = target.params;
  ir::Pattern& p = nm.pattern;
  const What name{"a value after '{}'", t.text};
  switch (t.id) {
    case kw("bump_size"):
      skip();
      nm.amount = read_float(name);
      return true;
    case kw("accuracy"): {
      skip();
      const Tok at = peek();
      const double a = read_float(name);
      if (!(a > 0) || !std::isfinite(a))
        fail(at.range, fmt::format("the accuracy must be positive, not {}", a));
      nm.accuracy = a;
      return true;
    }
    case kw("slope_map"):
      skip();
      read_slope_map(nm.slope_map);
      return true;
    case kw("no_bump_scale"):
      skip();
      nm.no_bump_scale = true;
      return true;
    case kw("control0"):
    case kw("control1"): {
      skip();
      const double v = read_float(name);
      if (nm.kind != ir::NormalKind::Quilted)
        fail(t.range, fmt::format("'{}' belongs to the quilted pattern only", t.text));
      (t.id == kw("control0") ? nm.control0 : nm.control1) = v;
      return true;
    }
    case kw("frequency"):
      skip();
      p.frequency = read_float(name);
      return true;
    case kw("phase"):
      skip();
      p.phase = read_float(name);
      return true;
    case kw("ramp_wave"):
    case kw("triangle_wave"):
    case kw("sine_wave"):
    case kw("scallop_wave"):
    case kw("cubic_wave"):
    case kw("poly_wave"):
      skip();
      p.wave = wave_keyword(t.id);
      if (p.wave == ir::Wave::Poly)
        p.exponent = optional_float_follows() ? read_float("the poly_wave's exponent") : 1.0;
      return true;
    case kw("turbulence"): {
      skip();
      const Value v = read_numeric({"the turbulence (a float or a vector)"});
      p.turbulence = v.kind == NumKind::Float ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.c[2]);
      p.has_turbulence = true;
      return true;
    }
    case kw("octaves"): {
      skip();
      const double o = read_float(name);
      p.octaves = std::isnan(o) ? 1 : static_cast<int>(std::clamp(o, 1.0, 10.0));
      return true;
    }
    case kw("omega"):
      skip();
      p.omega = static_cast<float>(read_float(name));
      return true;
    case kw("lambda"):
      skip();
      p.lambda = static_cast<float>(read_float(name));
      return true;
    case kw("mortar"):
      skip();
      p.mortar = read_float(name);
      return true;
    case kw("brick_size"): {
      skip();
      const Value v = read_numeric({"the brick_size (a float or a vector)"});
      const Vec3 size = v.kind == NumKind::Float ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.c[2]);
      if (!(size.x != 0 && size.y != 0 && size.z != 0))
        fail(t.range, "the brick_size must not be zero in any direction");
      p.brick_size = size;
      return true;
    }
    case kw("agate_turb"):
      skip();
      p.agate_turb = read_float(name);
      return true;
    case kw("noise_generator"): {
      skip();
      const Tok at = peek();
      const double g = read_float(name);
      if (!(g == 1 || g == 2 || g == 3))
        fail(at.range, fmt::format("the noise_generator is 1, 2 or 3, not {}", g));
      p.noise_generator = static_cast<int>(g);
      return true;
    }
    default: return false;
  }
}

void Interpreter::read_normal_body(const Tok& open, std::shared_ptr<const NormalValue>& target,
                                   std::optional<Unsupported>& unsupported, bool pattern_optional,
                                   uint16_t close) {
  struct Depth {
    int& d;
    explicit Depth(int& v) : d(++v) {}
    ~Depth() { --d; }
  } depth(normal_nesting_);
  if (normal_nesting_ > kMaxNormalNesting)
    fail(open.range, fmt::format("normals are nested more than {} deep here", kMaxNormalNesting));
  NormalValue nv = target ? *target : NormalValue{};
  // `normal { N }` alone shares N's value, as a scene's many objects of one normal should.
  std::shared_ptr<const NormalValue> base_value;
  bool changed = false;
  bool first = true;
  bool go_on = true;
  read_block_items(open, "normal", kNormalItems, close, [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::Normal, kNormalItems, unsupported)) {
      if (*base) {
        base_value = std::get<std::shared_ptr<const NormalValue>>((*base)->value);
        nv = *base_value;
      }
      return true;
    }
    changed = true;
    if (t.is(ast::TokenKind::Keyword)) {
      const bool had = unsupported.has_value();
      if (read_normal_pattern(t, nv, unsupported)) return true;
      if (!had && unsupported) {
        go_on = false;
        return false;
      }
      if (t.is_kw(kw("normal_map"))) {
        skip();
        if (nv.params.kind != ir::NormalKind::Slope || is_list_pattern(nv.params.pattern.kind))
          fail(t.range, "a normal_map follows a pigment pattern (such as gradient or bozo), as in POV-Ray");
        if (!read_normal_map(nv.map, unsupported)) {
          go_on = false;
          return false;
        }
        return true;
      }
      if (read_normal_modifier(t, nv)) return true;
      if (read_pattern_option(t, nv.params.pattern)) return true;
    }
    if (auto x = read_transform_item()) {
      nv.params.pattern.to_pattern = nv.params.pattern.to_pattern * x->to_local;
      nv.params.pattern.identity = false;
      return true;
    }
    go_on = !other_item(Context::Normal, "normal", kNormalItems, unsupported, &open);
    return go_on;
  });
  if (go_on && !unsupported && !nv.has_pattern && !pattern_optional)
    fail(open.range, "this normal has no pattern", "name one first, as in 'normal { bumps 0.5 }'");
  target = base_value && !changed ? base_value : std::make_shared<const NormalValue>(std::move(nv));
}

}  // namespace povc::lower
