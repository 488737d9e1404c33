// Pigments, finishes, textures and interiors, with POV-Ray's modify-in-place semantics: an item
// changes what the target has so far, and `pigment { NAME ... }`, `finish { NAME ... }`,
// `texture { NAME ... }`, `interior { NAME ... }` start from a copy of the declaration. Each
// reader starts after the block's '{' and reads through its '}'.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grammar/keywords.h"
#include "lower/features.h"
#include "lower/interp.h"
#include "trace/function.h"
#include "lower/scene_builder.h"
#include "lower/transform.h"

namespace povc::lower {

using grammar::kw;

namespace {

// A wave keyword's wave (ramp_wave ... poly_wave).
ir::Wave wave_of(uint16_t id) {
  switch (id) {
    case kw("triangle_wave"): return ir::Wave::Triangle;
    case kw("sine_wave"): return ir::Wave::Sine;
    case kw("scallop_wave"): return ir::Wave::Scallop;
    case kw("cubic_wave"): return ir::Wave::Cubic;
    case kw("poly_wave"): return ir::Wave::Poly;
    default: return ir::Wave::Ramp;
  }
}

constexpr std::string_view kPigmentItems[] = {"color", "colour", "rgb",   "rgbf", "rgbt",   "rgbft",
                                              "srgb",  "red",    "green", "blue", "filter", "transmit"};
constexpr std::string_view kFinishItems[] = {"ambient",    "diffuse",    "brilliance", "phong",
                                             "phong_size", "specular",   "roughness",  "metallic",
                                             "reflection", "refraction", "ior",        "reflection_exponent",
                                             "conserve_energy", "irid"};
constexpr std::string_view kTextureItems[] = {"pigment", "finish", "normal",      "texture_map", "tiles",
                                              "translate", "rotate", "scale", "matrix"};
constexpr std::string_view kInteriorItems[] = {"ior"};
constexpr std::string_view kMaterialItems[] = {"texture", "interior", "translate", "rotate",
                                               "scale",   "matrix",   "transform"};
constexpr std::string_view kFogItems[] = {
    "fog_type", "distance", "color",      "colour",     "rgb",     "rgbf",  "rgbt",   "rgbft", "fog_offset",
    "fog_alt",  "up",       "turbulence", "turb_depth", "octaves", "omega", "lambda", "rotate"};
constexpr std::string_view kSkySphereItems[] = {"pigment", "translate", "rotate",
                                                "scale",   "matrix",    "transform"};

using ir::PatternKind;

struct PatternWord {
  std::string_view word;
  PatternKind kind;
};
constexpr PatternWord kPatternWords[] = {
    {"checker", PatternKind::Checker},
    {"hexagon", PatternKind::Hexagon},
    {"brick", PatternKind::Brick},
    {"gradient", PatternKind::Gradient},
    {"marble", PatternKind::Marble},
    {"wood", PatternKind::Wood},
    {"onion", PatternKind::Onion},
    {"spherical", PatternKind::Spherical},
    {"cylindrical", PatternKind::Cylindrical},
    {"planar", PatternKind::Planar},
    {"radial", PatternKind::Radial},
    {"boxed", PatternKind::Boxed},
    {"agate", PatternKind::Agate},
    {"bozo", PatternKind::Bozo},
    {"spotted", PatternKind::Bozo},
    {"bumps", PatternKind::Bozo},
    {"granite", PatternKind::Granite},
    {"leopard", PatternKind::Leopard},
    {"dents", PatternKind::Dents},
    {"wrinkles", PatternKind::Wrinkles},
    {"average", PatternKind::Average},
    {"image_map", PatternKind::ImageMap},
    {"image_pattern", PatternKind::ImagePattern},
    {"crackle", PatternKind::Crackle},
    {"cells", PatternKind::Cells},
    {"spiral1", PatternKind::Spiral1},
    {"spiral2", PatternKind::Spiral2},
    {"mandel", PatternKind::Fractal},
    {"julia", PatternKind::Fractal},
    {"magnet", PatternKind::Fractal},
    {"tiling", PatternKind::Tiling},
};

const PatternWord* pattern_word(const Tok& t) {
  if (!t.is(ast::TokenKind::Keyword)) return nullptr;
  for (const PatternWord& w : kPatternWords)
    if (t.text == w.word) return &w;
  return nullptr;
}

// How many pigments a list pattern takes (0: the pattern takes a map).
int list_size(PatternKind k) {
  switch (k) {
    case PatternKind::Checker: return 2;
    case PatternKind::Hexagon: return 3;
    case PatternKind::Brick: return 2;
    default: return 0;
  }
}

PatternMapValue entry(double v, double r, double g, double b) {
  return {v, PigmentValue{{r, g, b, 0, 0}, nullptr}};
}

// The map POV-Ray 3.7 gives a pattern written without one (average has none: it needs its own).
std::vector<PatternMapValue> default_map(std::string_view word) {
  if (word == "average") return {};
  if (word == "checker") return {entry(0, 0, 0, 1), entry(1, 0, 1, 0)};
  if (word == "hexagon") return {entry(0, 0, 0, 1), entry(1, 0, 1, 0), entry(2, 1, 0, 0)};
  if (word == "brick") return {entry(0, 0.5, 0.5, 0.5), entry(1, 0.6, 0.15, 0.15)};
  if (word == "agate")
    return {entry(0, 1, 1, 1),         entry(0.5, 0.95, 0.75, 0.5), entry(0.5, 0.9, 0.7, 0.5),
            entry(0.6, 0.9, 0.7, 0.4), entry(0.6, 1, 0.7, 0.4),     entry(1, 0.6, 0.3, 0)};
  if (word == "bozo")
    return {entry(0.4, 1, 1, 1), entry(0.4, 0, 1, 0), entry(0.6, 0, 1, 0),
            entry(0.6, 0, 0, 1), entry(0.8, 0, 0, 1), entry(0.8, 1, 0, 0)};
  if (word == "marble") return {entry(0, 0.9, 0.8, 0.8), entry(0.9, 0.9, 0.08, 0.08), entry(0.9, 0, 0, 0)};
  if (word == "radial")
    return {entry(0, 0, 1, 1), entry(0.333, 1, 1, 0), entry(0.666, 1, 0, 1), entry(1, 0, 1, 1)};
  if (word == "wood") return {entry(0.6, 0.666, 0.312, 0.2), entry(0.6, 0.4, 0.1333, 0.066)};
  if (word == "mandel")
    return {entry(0.001, 0, 0, 0), entry(0.001, 0, 1, 1), entry(0.012, 1, 1, 0), entry(0.015, 1, 0, 1),
            entry(0.1, 0, 1, 1)};
  return {entry(0, 0, 0, 0), entry(1, 1, 1, 1)};
}

// POV-Ray's limit on a colour_map's or pigment_map's entries.
constexpr size_t kMaxMapEntries = 256;
// How deeply pigments may hold pigments (pigment_map, a list's pigment { }).
constexpr int kMaxPigmentNesting = 64;

// An average pigment's entry may begin with its weight, a float (1 without one).
bool starts_weight(const Tok& t, const Symbol* named) {
  if (t.is(ast::TokenKind::Identifier)) return named && named->kind == Kind::Float;
  return t.is(ast::TokenKind::Number) || t.is_punct('(') || t.is_punct('-') || t.is_punct('+');
}

bool starts_colour_expression(const Tok& t) {
  if (t.is(ast::TokenKind::Number) || t.is_punct('<') || t.is_punct('(') || t.is_punct('-') ||
      t.is_punct('+'))
    return true;
  return t.is(ast::TokenKind::Keyword) && grammar::is_colour_keyword(t.id);
}

// A new pattern in `pat`, keeping the transform and turbulence written before it.
void start_pattern(PatternValue& pat, PatternKind kind) {
  const ir::Pattern old = pat.params;
  pat = PatternValue{};
  pat.params.identity = old.identity;
  pat.params.to_pattern = old.to_pattern;
  pat.params.has_turbulence = old.has_turbulence;
  pat.params.turbulence = old.turbulence;
  pat.params.warps = old.warps;
  pat.params.kind = kind;
  pat.params.noise_generator = 0;  // the scene's, unless the pattern says
}

}  // namespace

std::optional<ir::PatternKind> pigment_pattern_kind(const Tok& t) {
  if (const PatternWord* w = pattern_word(t)) return w->kind;
  return std::nullopt;
}

// Uses of a declared name inside a block: the symbol if it is of `kind`, after reporting a name
// that is missing, of another kind, or unusable (recorded in `unsupported`: null is returned).
Symbol* Interpreter::named(const Tok& name) {
  Symbol* s = symbols_.find(name.text);
  if (s && s->kind == Kind::Array && at_punct('[')) return array_element(*s, name, ElementUse::Read);
  return s;
}

Symbol* Interpreter::block_base(const Tok& name, Kind kind, std::optional<Unsupported>& unsupported) {
  Symbol* s = named(name);
  if (!s) {
    fail_undeclared(name);
  }
  if (s->kind == Kind::Invalid) throw StatementFailed{};
  if (s->kind == Kind::Unsupported) {
    if (!unsupported) {
      unsupported = std::get<Boxed<Unsupported>>(s->value);
      unsupported->trail.push_back({name.range, fmt::format("'{}' is used here", name.text)});
    }
    return nullptr;
  }
  if (s->kind != kind) {
    error(name.range,
          fmt::format("expected {} but '{}' is {}", kind_phrase(kind), name.text, kind_phrase(s->kind)))
        .with_note(s->declared, fmt::format("'{}' is declared here", name.text));
    throw StatementFailed{};
  }
  return s;
}

// The first item of a finish, texture or interior may name a declared one to start from: an
// undeclared name there is reported as such, unless it is a misspelled keyword of the block.
void Interpreter::undeclared_base(const Tok& name, std::span<const std::string_view> items) {
  if (!name.is(ast::TokenKind::Identifier) || symbols_.find(name.text) ||
      grammar::nearest_keyword(name.text, items))
    return;
  fail_undeclared(name);
}

// A macro called where a block's items are read: its body is read as if written here.
bool Interpreter::macro_item(const Tok& t) {
  if (!t.is(ast::TokenKind::Identifier)) return false;
  Symbol* s = symbols_.find(t.text);
  if (!s || s->kind != Kind::Macro) return false;
  skip();
  call_macro(t, *std::get<std::shared_ptr<const MacroDef>>(s->value));
  return true;
}

std::optional<Symbol*> Interpreter::leading_base(const Tok& t, bool& first, Kind kind,
                                                 std::span<const std::string_view> items,
                                                 std::optional<Unsupported>& unsupported) {
  if (!first) return std::nullopt;
  undeclared_base(t, items);
  first = false;
  if (!t.is(ast::TokenKind::Identifier) || !symbols_.find(t.text)) return std::nullopt;
  skip();
  return block_base(t, kind, unsupported);
}

bool pigment_may_transmit(const PigmentValue& pigment) {
  if (!pigment.pattern) return pigment.colour.f != 0 || pigment.colour.t != 0;
  for (const PatternMapValue& e : pigment.pattern->map)
    if (pigment_may_transmit(e.pigment)) return true;
  return false;
}

void transform_pigment(PigmentValue& pigment, const Mat4& to_local) {
  if (!pigment.pattern) return;
  auto moved = std::make_shared<PatternValue>(*pigment.pattern);
  moved->params.to_pattern = moved->params.to_pattern * to_local;
  moved->params.identity = false;
  pigment.pattern = std::move(moved);
}

// One item of a list pattern: a colour, or `pigment { ... }`.
bool Interpreter::read_list_item(PigmentValue& item, std::optional<Unsupported>& unsupported) {
  const Tok t = peek();
  if (t.is_kw(kw("pigment"))) {
    skip();
    const Tok open = open_block("pigment");
    item = PigmentValue{};
    read_pigment_body(open, item, unsupported);
    return true;
  }
  bool colour = starts_colour_expression(t);
  if (t.is(ast::TokenKind::Identifier)) {
    const Symbol* s = symbols_.find(t.text);
    colour = s && kind_is_numeric(s->kind);
  }
  if (!colour) return false;
  item = PigmentValue{read_colour("a colour of the list"), nullptr};
  return true;
}

// `color_map { NAME }`, `pigment_map { NAME }`: the first item of a map may name a declared map of
// its kind, which is then the whole map (POV-Ray 3.7 takes nothing else in the braces). False if
// `t` is not a name; else the block is read through its '}' (passed over if the name's value is
// unusable, recorded in `unsupported`).
bool Interpreter::read_declared_map(const Tok& t, Kind kind, std::string_view block,
                                    std::vector<PatternMapValue>& map,
                                    std::optional<Unsupported>& unsupported) {
  if (!t.is(ast::TokenKind::Identifier)) return false;
  skip();
  const Symbol* s = block_base(t, kind, unsupported);
  if (!s) {
    skip_block_rest();
    return true;
  }
  map = std::get<Boxed<MapValue>>(s->value).get().entries;
  const Tok after = peek();
  if (after.is_punct('}')) {
    skip();
    return true;
  }
  error(after.range,
        fmt::format("expected '}}' after the declared {} '{}': it stands alone in its braces", block, t.text))
      .with_help(fmt::format(
          "POV-Ray 3.7 takes a declared {} alone; write all the entries in a new one instead", block));
  skip_block_rest();  // the map's other items are not read again as the pigment's
  throw StatementFailed{};
}

// `colour_map { [v C] ... }` (also `[v1, v2 C1 C2]`, or a declared map), after the keyword.
void Interpreter::read_colour_map(std::vector<PatternMapValue>& map,
                                  std::optional<Unsupported>& unsupported) {
  const Tok open = open_block("color_map");
  if (read_declared_map(peek(), Kind::ColourMap, "color_map", map, unsupported)) return;
  std::vector<PatternMapValue> out;
  for (;;) {
    const Tok t = peek();
    if (t.is_punct('}')) {
      skip();
      break;
    }
    if (t.is_end()) fail_unclosed(open, "color_map");
    expect_punct('[', "expected '[' to start an entry of the color_map, or '}' to close it");
    const double v1 = read_float("the entry's value (a float)");
    accept_punct(',');
    if (peek().is(ast::TokenKind::Number)) {
      const double v2 = read_float("the entry's second value (a float)");
      accept_punct(',');
      const Colour c1 = read_colour("the entry's first colour");
      accept_punct(',');
      const Colour c2 = read_colour("the entry's second colour");
      out.push_back({v1, PigmentValue{c1, nullptr}});
      out.push_back({v2, PigmentValue{c2, nullptr}});
    } else {
      out.push_back({v1, PigmentValue{read_colour("the entry's colour"), nullptr}});
    }
    expect_punct(']', "expected ']' to close the color_map's entry");
    if (out.size() > kMaxMapEntries)
      fail(t.range, fmt::format("a color_map holds at most {} entries", kMaxMapEntries));
  }
  if (out.empty()) fail(open.range, "a color_map needs at least one entry");
  map = std::move(out);
}

// `pigment_map { [v PIGMENT_BODY] ... }`, after the keyword (for an average pigment, `weights`:
// v is a weight, 1 if left out); false if an entry used a feature povc lacks (recorded in
// `unsupported`), which leaves the rest of the pigment unread.
bool Interpreter::read_pigment_map(std::vector<PatternMapValue>& map, std::optional<Unsupported>& unsupported,
                                   bool weights) {
  const Tok open = open_block("pigment_map");
  const bool had = unsupported.has_value();
  if (read_declared_map(peek(), Kind::PigmentMap, "pigment_map", map, unsupported))
    return had || !unsupported;
  std::vector<PatternMapValue> out;
  for (;;) {
    const Tok t = peek();
    if (t.is_punct('}')) {
      skip();
      break;
    }
    if (t.is_end()) fail_unclosed(open, "pigment_map");
    const Tok bracket =
        expect_punct('[', "expected '[' to start an entry of the pigment_map, or '}' to close it");
    PatternMapValue e;
    const Tok first = peek();
    const bool weight =
        !weights ||
        starts_weight(first, first.is(ast::TokenKind::Identifier) ? symbols_.find(first.text) : nullptr);
    e.value =
        weight ? read_float(weights ? "the entry's weight (a float)" : "the entry's value (a float)") : 1.0;
    accept_punct(',');
    const bool had_before = unsupported.has_value();
    read_pigment_body(bracket, e.pigment, unsupported, ']');
    if (!had_before && unsupported) {
      skip_block_rest();  // the entry's rest and the map's '}' are passed over: now the pigment's
      return false;
    }
    out.push_back(std::move(e));
    if (out.size() > kMaxMapEntries)
      fail(t.range, fmt::format("a pigment_map holds at most {} entries", kMaxMapEntries));
  }
  if (out.empty()) fail(open.range, "a pigment_map needs at least one entry");
  map = std::move(out);
  return true;
}

// A warp goes before the transforms written so far (POV-Ray's chain runs from the latest item
// written): they become a step after it, and the pattern's to_pattern starts again.
void add_warp(ir::Pattern& p, const ir::Warp& w) {
  if (!p.identity) {
    ir::Warp moved;
    moved.to_local = p.to_pattern;
    p.warps.insert(p.warps.begin(), moved);
    p.to_pattern = Mat4(1.0);
    p.identity = true;
  }
  p.warps.insert(p.warps.begin(), w);
}

namespace {

// POV-Ray's checks of a repeated black hole: its centre at least a radius from the cell's
// origin, its cells large enough to hold it.
void check_black_hole(ir::Warp& w) {
  if (!w.repeat) return;
  for (int k = 0; k < 3; ++k) {
    if (!(w.repeat_vector[k] > 0)) continue;
    if (w.center[k] < w.radius) w.center[k] = w.radius;
    w.repeat_vector[k] = std::max(w.repeat_vector[k], w.center[k] + w.radius);
    if (w.repeat_vector[k] < 1e-10) w.repeat_vector[k] = 0;
  }
}

}  // namespace

// The body of `warp { ... }` after the keyword: turbulence, repeat or black_hole; nothing if
// it is another warp, which povc does not have yet (recorded in `unsupported`).
std::optional<ir::Warp> Interpreter::read_warp(std::optional<Unsupported>& unsupported) {
  const Tok open = open_block("warp");
  const Tok kind = next();
  ir::Warp w;
  auto option = [&](uint16_t id) { return accept_kw(id); };
  if (kind.is_kw(kw("turbulence"))) {
    w.kind = ir::WarpKind::Turbulence;
    const Value v = read_numeric({"the turbulence (a float or a vector)"});
    w.turbulence = v.kind == NumKind::Float ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.c[2]);
    for (;;) {
      if (option(kw("octaves"))) {
        const double o = read_float("a value after 'octaves'");
        w.octaves = std::isnan(o) ? 1 : static_cast<int>(std::clamp(o, 1.0, 10.0));
      } else if (option(kw("omega"))) {
        w.omega = static_cast<float>(read_float("a value after 'omega'"));
      } else if (option(kw("lambda"))) {
        w.lambda = static_cast<float>(read_float("a value after 'lambda'"));
      } else {
        break;
      }
    }
  } else if (kind.is_kw(kw("repeat"))) {
    w.kind = ir::WarpKind::Repeat;
    const Tok at = peek();
    const Vec3 r = read_vector("the repeat's direction and width (a vector)");
    const int axes = (r.x != 0) + (r.y != 0) + (r.z != 0);
    if (axes != 1)
      fail(at.range, axes == 0 ? "no axis given in the repeat" : "a warp repeats along one axis only");
    w.axis = r.x != 0 ? 0 : r.y != 0 ? 1 : 2;
    w.width = r[w.axis];
    for (;;) {
      if (option(kw("offset"))) {
        w.offset = read_vector("the repeat's offset (a vector)");
      } else if (option(kw("flip"))) {
        const Vec3 f = read_vector("the repeat's flip (a vector)");
        w.flip = Vec3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1, f.z != 0 ? -1 : 1);
      } else {
        break;
      }
    }
  } else if (kind.is_kw(kw("black_hole"))) {
    w.kind = ir::WarpKind::BlackHole;
    w.center = read_vector("the black hole's centre (a vector)");
    accept_punct(',');
    const Tok at = peek();
    w.radius = read_float("the black hole's radius (a float)");
    if (!(w.radius > 0))
      fail(at.range, fmt::format("the black hole's radius must be positive, not {}", w.radius));
    for (;;) {
      const Tok t = peek();
      if (option(kw("strength"))) {
        w.strength = read_float("a value after 'strength'");
      } else if (option(kw("falloff"))) {
        w.power = read_float("a value after 'falloff'");
      } else if (option(kw("inverse"))) {
        w.inverted = true;
      } else if (option(kw("type"))) {
        w.type = static_cast<int>(read_float("a value after 'type'"));
      } else if (option(kw("repeat"))) {
        w.repeat_vector = read_vector("the black hole's repeat (a vector)");
        w.repeat = true;
      } else if (t.is_kw(kw("turbulence"))) {
        if (!unsupported) unsupported = Unsupported{"'turbulence' in a black_hole warp", t.range, {}};
        skip_block_rest();
        return std::nullopt;
      } else {
        break;
      }
    }
    check_black_hole(w);
  } else {
    if (!unsupported) unsupported = Unsupported{fmt::format("'warp {{ {} }}'", kind.text), kind.range, {}};
    skip_block_rest();
    return std::nullopt;
  }
  expect_closing('}', open, "expected '}' to close the warp");
  return w;
}

// An average pigment needs a pigment_map whose weights do not sum to 0 (POV-Ray divides by them).
void Interpreter::check_average(const PatternValue& pat, const std::optional<SourceRange>& at) {
  if (!at) return;  // a declared average pigment, checked where it was made
  if (pat.map.empty())
    fail(*at, "an average pigment needs a pigment_map",
         "write 'pigment_map { [WEIGHT PIGMENT] ... }' after 'average'");
  double total = 0;
  for (const PatternMapValue& e : pat.map) total += e.value;
  if (total == 0) fail(*at, "the weights of this average pigment's pigment_map sum to 0");
}

// A pattern's modifier at `t` (frequency, phase, a wave, turbulence and its octaves, omega and
// lambda, agate_turb, mortar, brick_size, a warp, noise_generator), read into `p`, as pigments,
// texture patterns (and normals) take them. Stop: a warp povc lacks, recorded in `unsupported`,
// the block's rest passed over.
Interpreter::PatternItem Interpreter::read_pattern_modifier(const Tok& t, ir::Pattern& p,
                                                            std::optional<Unsupported>& unsupported) {
  if (!t.is(ast::TokenKind::Keyword)) return PatternItem::None;
  if (read_pattern_option(t, p)) return PatternItem::Read;  // crackle's and the fractals' own
  const What name{"a value after '{}'", t.text};
  switch (t.id) {
    case kw("frequency"):
      skip();
      p.frequency = read_float(name);
      return PatternItem::Read;
    case kw("phase"):
      skip();
      p.phase = read_float(name);
      return PatternItem::Read;
    case kw("ramp_wave"):
    case kw("triangle_wave"):
    case kw("sine_wave"):
    case kw("scallop_wave"):
    case kw("cubic_wave"):
    case kw("poly_wave"):
      skip();
      p.wave = wave_of(t.id);
      if (p.wave == ir::Wave::Poly)
        p.exponent = optional_float_follows() ? read_float("the poly_wave's exponent") : 1.0;
      return PatternItem::Read;
    case kw("turbulence"): {
      skip();
      const Value v = read_numeric({"the turbulence (a float or a vector)"});
      p.turbulence = v.kind == NumKind::Float ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.c[2]);
      p.has_turbulence = true;
      return PatternItem::Read;
    }
    case kw("octaves"): {
      skip();
      const double o = read_float(name);
      p.octaves = std::isnan(o) ? 1 : static_cast<int>(std::clamp(o, 1.0, 10.0));
      return PatternItem::Read;
    }
    case kw("omega"):
      skip();
      p.omega = static_cast<float>(read_float(name));
      return PatternItem::Read;
    case kw("lambda"):
      skip();
      p.lambda = static_cast<float>(read_float(name));
      return PatternItem::Read;
    case kw("agate_turb"):
      skip();
      p.agate_turb = read_float(name);
      return PatternItem::Read;
    case kw("mortar"):
      skip();
      p.mortar = read_float(name);
      return PatternItem::Read;
    case kw("brick_size"): {
      skip();
      const Value v = read_numeric({"the brick_size (a float or a vector)"});
      const Vec3 size = v.kind == NumKind::Float ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.c[2]);
      if (!(size.x != 0 && size.y != 0 && size.z != 0))
        fail(t.range, "the brick_size must not be zero in any direction");
      p.brick_size = size;
      return PatternItem::Read;
    }
    case kw("warp"): {
      skip();
      const std::optional<ir::Warp> w = read_warp(unsupported);
      if (!w) {
        skip_block_rest();
        return PatternItem::Stop;
      }
      add_warp(p, *w);
      return PatternItem::Read;
    }
    case kw("noise_generator"): {
      skip();
      const Tok at = peek();
      const double g = read_float(name);
      if (!(g == 1 || g == 2 || g == 3))
        fail(at.range, fmt::format("the noise_generator is 1, 2 or 3, not {}", g));
      p.noise_generator = static_cast<int>(g);
      return PatternItem::Read;
    }
    default: break;
  }
  return PatternItem::None;
}

void Interpreter::read_pigment_body(const Tok& open, PigmentValue& target,
                                    std::optional<Unsupported>& unsupported, uint16_t close) {
  struct Depth {
    int& d;
    explicit Depth(int& v) : d(++v) {}
    ~Depth() { --d; }
  } depth(pigment_nesting_);
  if (pigment_nesting_ > kMaxPigmentNesting)
    fail(open.range, fmt::format("pigments are nested more than {} deep here", kMaxPigmentNesting));
  // The pattern being built (from the target's, if it has one); written back at the end.
  PatternValue pat = target.pattern ? *target.pattern : PatternValue{};
  bool patterned = static_cast<bool>(target.pattern);
  bool changed = false;
  auto need_pattern = [&](const Tok& t) {
    if (!patterned)
      warning(t.range, fmt::format("'{}' has no effect on a pigment without a pattern", t.text));
    changed = true;
  };
  // A pigment holds one colour, after a declared pigment or alone: POV-Ray 3.7 stops at a
  // second one ("Cannot parse input").
  std::optional<SourceRange> colour_at;
  auto one_colour = [&](const SourceRange& here) {
    if (colour_at) {
      error(here, "a pigment holds one colour: this one follows another")
          .with_note(*colour_at, "the pigment's colour is here")
          .with_help("POV-Ray 3.7 stops at a second colour in a pigment; keep one");
      throw StatementFailed{};
    }
  };
  bool go_on = true;
  std::optional<SourceRange> average_at;  // where `average` was written, until its map is read
  read_block_items(open, "pigment", kPigmentItems, close, [&](const Tok& t) {
    if (t.is(ast::TokenKind::Identifier)) {
      // A declared pigment, or a colour expression (which may go on: `Red * 0.5`).
      const Expr e = read_expression("a colour or a pigment");
      one_colour(e.range);
      if (e.other && e.other->kind == Kind::Pigment) {
        target = std::get<PigmentValue>(e.other->value);
        pat = target.pattern ? *target.pattern : PatternValue{};
        patterned = static_cast<bool>(target.pattern);
        changed = false;
        return true;
      }
      if (e.other) fail_other(e, "a colour or a pigment");
      if (e.is_string) fail(e.range, "expected a colour or a pigment but this is a string");
      target.colour = to_colour(e.num);
      read_channels(target.colour);  // `White filter 0.25`, as POV-Ray reads it
      patterned = changed = false;
      colour_at = e.range;
      return true;
    }
    if (starts_colour_expression(t)) {
      target.colour = read_colour("a colour");
      const SourceRange here{t.range.file, t.range.begin, last_range_.end};
      one_colour(here);
      patterned = changed = false;
      colour_at = here;
      return true;
    }
    if (t.is_kw(kw("function")) || t.is_kw(kw("pigment_pattern"))) {
      // `function { ... }`, `pigment_pattern { ... }`: a function's value is the pattern's.
      skip();
      const std::shared_ptr<const ir::Function> f = read_pattern_function(t, unsupported);
      if (!f) {
        skip_block_rest();
        go_on = false;
        return false;
      }
      start_pattern(pat, PatternKind::Function);
      pat.params.function = f;
      pat.map = default_map("function");
      patterned = changed = true;
      return true;
    }
    if (const PatternWord* w = pattern_word(t)) {
      skip();
      start_pattern(pat, w->kind);
      if (w->kind == PatternKind::Marble || w->kind == PatternKind::Wood)
        pat.params.wave = ir::Wave::Triangle;
      if (w->kind == PatternKind::Agate) pat.params.has_turbulence = true;
      pat.map = default_map(w->word);
      pat.default_map = true;
      patterned = changed = true;
      if (w->kind == PatternKind::Average) average_at = t.range;
      if (w->kind == PatternKind::ImageMap || w->kind == PatternKind::ImagePattern) {
        pat.params.frequency = 0;  // POV-Ray's: the image's value is not repeated
        pat.params.image = read_image_block(
            w->kind == PatternKind::ImageMap ? ImageBlock::Map : ImageBlock::Pattern, nullptr, unsupported);
        if (!pat.params.image) {
          skip_block_rest();
          go_on = false;
          return false;
        }
      }
      read_pattern_arguments(t, pat.params);
      if (const int n = list_size(w->kind)) {
        pat.list = true;
        for (int k = 0; k < n; ++k) {
          if (!read_list_item(pat.map[static_cast<size_t>(k)].pigment, unsupported)) break;
          accept_punct(',');
        }
      }
      return true;
    }
    if (t.is(ast::TokenKind::Keyword)) {
      if (read_pattern_option(t, pat.params)) {
        changed = true;
        return true;
      }
      const What name{"a value after '{}'", t.text};
      switch (t.id) {
        case kw("color_map"):
        case kw("colour_map"): {
          skip();
          need_pattern(t);
          if (patterned && pat.params.kind == PatternKind::Average)
            fail(t.range, "an average pigment takes a pigment_map, not a color_map",
                 "write the colours as pigments: pigment_map { [1 rgb ...] ... }");
          const bool had = unsupported.has_value();
          read_colour_map(pat.map, unsupported);
          pat.list = false;
          pat.default_map = false;
          if (!had && unsupported) {
            skip_block_rest();
            go_on = false;
            return false;
          }
          return true;
        }
        case kw("pigment_map"): {
          skip();
          need_pattern(t);
          if (!read_pigment_map(pat.map, unsupported, pat.params.kind == PatternKind::Average)) {
            go_on = false;
            return false;
          }
          pat.list = false;
          pat.default_map = false;
          return true;
        }
        default: break;
      }
      const PatternItem item = read_pattern_modifier(t, pat.params, unsupported);
      if (item == PatternItem::Read) {
        need_pattern(t);
        return true;
      }
      if (item == PatternItem::Stop) {
        need_pattern(t);
        go_on = false;
        return false;
      }
    }
    if (auto x = read_transform_item()) {
      // A plain colour is the same wherever it is moved; a pattern moves.
      if (patterned) {
        pat.params.to_pattern = pat.params.to_pattern * x->to_local;
        pat.params.identity = false;
        changed = true;
      }
      return true;
    }
    go_on = !other_item(Context::Pigment, "pigment", kPigmentItems, unsupported, &open);
    return go_on;
  });
  if (patterned && pat.params.kind == PatternKind::Average && !unsupported) check_average(pat, average_at);
  // POV-Ray picks a pattern's default map by its final kind: only mandel of exponent 2 has its own.
  if (patterned && pat.default_map && pat.params.kind == PatternKind::Fractal) {
    const ir::Fractal& f = pat.params.fractal;
    pat.map = default_map(f.kind == ir::FractalKind::Mandel && f.exponent == 2 ? "mandel" : "julia");
  }
  if (!patterned) {
    target.pattern = nullptr;
  } else if (changed || !target.pattern) {
    target.pattern = std::make_shared<const PatternValue>(std::move(pat));
  }
  (void)go_on;
}

void Interpreter::read_finish_body(const Tok& open, FinishValue& target,
                                   std::optional<Unsupported>& unsupported) {
  auto grey_or_colour = [&](What what) { return read_colour(what, true).rgb(); };
  bool first = true;
  read_block_items(open, "finish", kFinishItems, [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::Finish, kFinishItems, unsupported)) {
      if (*base) target = std::get<Boxed<FinishValue>>((*base)->value);
      return true;
    }
    if (!t.is(ast::TokenKind::Keyword)) {
      if (t.is(ast::TokenKind::Identifier))
        other_item(Context::Finish, "finish", kFinishItems, unsupported, &open);
      fail(t.range, fmt::format("unexpected {} in finish: expected '}}' to close the finish", describe(t)));
    }
    const What name{"a value after '{}'", t.text};
    switch (t.id) {
      case kw("ambient"):
        skip();
        target.ambient = grey_or_colour({"a colour or a float after '{}'", t.text});
        return true;
      case kw("diffuse"):
        skip();
        target.diffuse = read_float(name);
        return true;
      case kw("brilliance"):
        skip();
        target.brilliance = read_float(name);
        return true;
      case kw("phong"):
        skip();
        target.phong = read_float(name);
        return true;
      case kw("phong_size"):
        skip();
        target.phong_size = read_float(name);
        return true;
      case kw("specular"):
        skip();
        target.specular = read_float(name);
        return true;
      case kw("roughness"): {
        skip();
        const Tok v = peek();
        target.roughness = read_float(name);
        if (target.roughness == 0) warning(v.range, "zero roughness used");
        return true;
      }
      case kw("metallic"): {
        skip();
        target.metallic = optional_float_follows() ? read_float("the metallic amount (a float)") : 1;
        return true;
      }
      case kw("reflection"): {
        skip();
        if (!at_punct('{')) {
          // The old form: one colour, straight on and at grazing angles alike.
          target.reflection = grey_or_colour("a colour or a float after 'reflection'");
          target.reflection_min = target.reflection;
          target.reflection_falloff = 1;
          target.reflection_fresnel = false;
          return true;
        }
        // reflection { [MIN,] MAX [fresnel B] [falloff F] [exponent E] [metallic M] }, as 3.7 reads it:
        // one colour is both; fresnel without a second colour starts from black.
        skip();
        const Vec3 first = grey_or_colour("the reflection colour");
        accept_punct(',');
        const Tok after = peek();
        const bool modifier = after.is(ast::TokenKind::Keyword) &&
                              (after.id == kw("fresnel") || after.id == kw("falloff") ||
                               after.id == kw("exponent") || after.id == kw("metallic"));
        const bool second = !at_punct('}') && !modifier;
        target.reflection_min = first;
        target.reflection = second ? grey_or_colour("the reflection colour at grazing angles") : first;
        for (;;) {
          const Tok m = peek();
          if (at_punct('}')) {
            skip();
            return true;
          }
          if (!m.is(ast::TokenKind::Keyword))
            fail(m.range, fmt::format("unexpected {} in reflection {{ ... }}: expected fresnel, falloff, "
                                      "exponent, metallic or '}}'", describe(m)));
          skip();
          switch (m.id) {
            case kw("fresnel"): {
              const Tok v = peek();
              const double on = optional_float_follows() ? read_float("'on' or 'off' after 'fresnel'") : 1;
              if (static_cast<int>(on) < 0 || static_cast<int>(on) > 1)
                fail(v.range, "fresnel must be true or false");
              target.reflection_fresnel = static_cast<int>(on) == 1;
              if (!second && target.reflection_fresnel) target.reflection_min = Vec3(0.0);
              break;
            }
            case kw("falloff"): target.reflection_falloff = read_float("the falloff (a float)"); break;
            case kw("exponent"): {
              const Tok v = peek();
              const double e = read_float("the reflection exponent (a float)");
              if (e == 0) fail(v.range, "the reflection exponent must not be 0");
              target.reflection_exponent = 1.0 / e;
              break;
            }
            case kw("metallic"):
              target.reflection_metallic =
                  optional_float_follows() ? read_float("the metallic amount (a float)") : 1;
              break;
            default:
              fail(m.range, fmt::format("'{}' does not belong in reflection {{ ... }}: expected fresnel, "
                                        "falloff, exponent, metallic or '}}'", m.text));
          }
        }
      }
      case kw("reflection_exponent"): {
        skip();
        const Tok v = peek();
        const double e = read_float(name);
        if (e == 0) fail(v.range, "the reflection exponent must not be 0");
        target.reflection_exponent = 1.0 / e;
        return true;
      }
      case kw("irid"): {
        // irid { AMOUNT [thickness T] [turbulence T] }: of a turbulence vector only x counts.
        skip();
        expect_punct('{', "'{' after 'irid'");
        target.irid = read_float("the irid amount (a float)");
        for (;;) {
          const Tok m = peek();
          if (at_punct('}')) {
            skip();
            return true;
          }
          if (m.is(ast::TokenKind::Keyword) && m.id == kw("thickness")) {
            skip();
            target.irid_thickness = read_float("the film thickness (a float)");
          } else if (m.is(ast::TokenKind::Keyword) && m.id == kw("turbulence")) {
            skip();
            target.irid_turbulence = grey_or_colour("the irid turbulence").x;
          } else {
            fail(m.range, fmt::format("unexpected {} in irid {{ ... }}: expected thickness, turbulence or '}}'",
                                      describe(m)));
          }
        }
      }
      case kw("conserve_energy"):
        skip();
        target.conserve_energy = true;
        return true;
      case kw("refraction"): {
        skip();
        const double v = read_float(name);
        target.refraction = v;
        if (v == 1) {
          warning(t.range, "'refraction' in a finish is POV-Ray 3.1 syntax, not needed any more")
              .with_help("a transparent pigment and 'interior { ior F }' are enough for refraction");
        } else {
          warning(
              t.range,
              fmt::format("povc ignores 'refraction {}' (POV-Ray 3.1 syntax); POV-Ray 3.7 scales the light "
                          "passing through the surface by it",
                          v))
              .with_help("use the pigment's filter and transmit to control how much light passes through");
        }
        return true;
      }
      case kw("ior"): {
        skip();
        const Tok v = peek();
        const double ior = read_float(name);
        if (!(ior > 0)) fail(v.range, fmt::format("the ior must be positive, not {}", ior));
        target.ior3_1 = ior;
        warning(t.range, "'ior' in a finish is POV-Ray 3.1 syntax; it sets the object's interior ior")
            .with_help(fmt::format("write 'interior {{ ior {} }}'", ior));
        return true;
      }
      default: break;
    }
    return !other_item(Context::Finish, "finish", kFinishItems, unsupported, &open);
  });
}

namespace {

constexpr size_t kMaxLayers = 1000;
constexpr std::string_view kNoPatternLayers =
    "POV-Ray 3.7 stops here ('Cannot parse input'); give the pattern's textures the layers instead";

}  // namespace

TextureValue Interpreter::lay(TextureValue top, const TextureValue& below, const SourceRange& where,
                              const std::optional<Unsupported>& unsupported) {
  if (!unsupported && (top.pattern || below.pattern))
    fail(where, "a texture pattern cannot be layered with other textures", std::string(kNoPatternLayers));
  TextureValue out = layer_over(std::move(top), below);
  // Each layer copies the list under it: a bound keeps a scene's loop of layers from going
  // quadratic (a thousand layers under a transparent top are far below any weight threshold).
  if (out.under && out.under->size() >= kMaxLayers)
    fail(where, fmt::format("a texture has at most {} layers", kMaxLayers));
  return out;
}

void Interpreter::surface_layer(ObjectValue& o, const SourceRange& where) {
  if (!o.has_texture) o.texture = default_texture_;
  if (o.texture.pattern)
    fail(where, "this would lay a texture over the object's texture pattern, which cannot be layered",
         std::string(kNoPatternLayers));
  o.has_texture = true;
}

bool Interpreter::read_texture_body(const Tok& open, TextureValue& target,
                                    std::optional<Unsupported>& unsupported, uint16_t close) {
  struct Depth {
    int& d;
    explicit Depth(int& v) : d(++v) {}
    ~Depth() { --d; }
  } depth(pigment_nesting_);  // a texture pattern's textures nest as pigments do, in the same bound
  if (pigment_nesting_ > kMaxPigmentNesting)
    fail(open.range, fmt::format("textures and pigments are nested more than {} deep here", kMaxPigmentNesting));
  bool first = true;
  const bool had_unsupported = unsupported.has_value();
  // A pattern may open the body only (POV-Ray: not after a declared texture, a pigment, finish or
  // normal), and then takes the rest of it.
  bool plain = false;
  std::optional<TexturePatternValue> pat;
  std::optional<SourceRange> pattern_at;
  bool gave_up = false;  // an item left the rest unreadable, passed over through the enclosing '}'
  auto item = [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::Texture, kTextureItems, unsupported)) {
      if (*base) target = std::get<Boxed<TextureValue>>((*base)->value);
      plain = true;
      return true;
    }
    if (pat) return read_texture_pattern(t, *pat, unsupported);
    if (!plain && (pattern_word(t) || t.is_kw(kw("tiles")) || t.is_kw(kw("function")) ||
                   t.is_kw(kw("pigment_pattern")))) {
      pat.emplace();
      pattern_at = t.range;
      return read_texture_pattern(t, *pat, unsupported);
    }
    if (target.pattern && (t.is_kw(kw("pigment")) || t.is_kw(kw("finish")) || t.is_kw(kw("normal"))))
      fail(t.range, fmt::format("a declared texture pattern takes no '{}': only transforms", t.text),
           "lay a new texture over it instead: texture { NAME } texture { ... }");
    if (t.is_kw(kw("pigment"))) {
      skip();
      plain = true;
      const Tok inner = open_block("pigment");
      read_pigment_body(inner, target.pigment, unsupported);
      return true;
    }
    if (t.is_kw(kw("finish"))) {
      skip();
      plain = true;
      const Tok inner = open_block("finish");
      read_finish_body(inner, target.finish, unsupported);
      return true;
    }
    if (t.is_kw(kw("normal"))) {
      skip();
      plain = true;
      const Tok inner = open_block("normal");
      read_normal_body(inner, target.normal, unsupported);
      return true;
    }
    if (auto x = read_transform_item()) {
      plain = true;
      transform_texture(target, x->to_local);
      return true;
    }
    return !other_item(Context::Texture, "texture", kTextureItems, unsupported, &open);
  };
  read_block_items(open, "texture", kTextureItems, close, [&](const Tok& t) {
    const bool go_on = item(t);
    gave_up = !go_on;
    return go_on;
  });
  if (!pat || (!had_unsupported && unsupported)) return !gave_up;
  if (pat->map.empty())
    fail(*pattern_at, "a texture pattern needs a texture_map (or, for checker, hexagon and brick, its textures)",
         "write 'texture_map { [VALUE texture body] ... }' after the pattern");
  if (pat->params.kind == PatternKind::Average) {
    double total = 0;
    for (const TexturePatternValue::Entry& e : pat->map) total += e.value;
    if (total == 0) fail(*pattern_at, "the weights of this average texture's texture_map sum to 0");
  }
  target = TextureValue{};
  target.pattern = std::make_shared<const TexturePatternValue>(std::move(*pat));
  return !gave_up;
}

// One item of a texture pattern, its keyword first (the pattern's own, tiles, a list's textures,
// texture_map, a modifier, a transform).
bool Interpreter::read_texture_pattern(const Tok& t, TexturePatternValue& pat,
                                       std::optional<Unsupported>& unsupported) {
  ir::Pattern& p = pat.params;
  auto texture_block = [&](TextureValue& into) {
    const Tok k = next();
    if (!k.is_kw(kw("texture"))) fail(k.range, "expected 'texture { ... }'");
    const Tok open = open_block("texture");
    read_texture_body(open, into, unsupported);
  };
  if (t.is_kw(kw("tiles"))) {
    // tiles { texture {...} ... tile2 texture {...} ... }: a checker, the first tiles' textures
    // at 1 and the second's at 0, the textures of each layered as written.
    skip();
    const Tok open = open_block("tiles");
    p.kind = PatternKind::Checker;
    pat.map = {{0, default_texture_}, {1, default_texture_}};
    for (size_t tile : {1u, 0u}) {
      bool any = false;
      while (peek().is_kw(kw("texture"))) {
        TextureValue layer = default_texture_;
        const Tok at = peek();
        texture_block(layer);
        pat.map[tile].texture =
            any ? lay(std::move(layer), pat.map[tile].texture, at.range, unsupported) : std::move(layer);
        any = true;
      }
      if (!any) fail(peek().range, tile == 1 ? "expected the first tile's 'texture { ... }'"
                                             : "expected the second tile's 'texture { ... }' after 'tile2'");
      if (tile == 1) {
        const Tok k = next();
        if (!k.is_kw(kw("tile2"))) fail(k.range, "expected 'tile2' between the two tiles' textures");
      }
    }
    expect_closing('}', open, "expected '}' to close the tiles");
    return true;
  }
  if (t.is_kw(kw("function")) || t.is_kw(kw("pigment_pattern"))) {
    skip();
    std::shared_ptr<const ir::Function> f = read_pattern_function(t, unsupported);
    if (!f) {
      skip_block_rest();
      return false;
    }
    p.kind = PatternKind::Function;
    p.function = std::move(f);
    p.noise_generator = 0;
    return true;
  }
  if (const PatternWord* w = pattern_word(t)) {
    skip();
    p.kind = w->kind;
    p.noise_generator = 0;  // the scene's, unless the pattern says
    if (w->kind == PatternKind::Marble || w->kind == PatternKind::Wood) p.wave = ir::Wave::Triangle;
    if (w->kind == PatternKind::Agate) p.has_turbulence = true;
    read_pattern_arguments(t, p);
    if (const int n = list_size(w->kind)) {
      pat.map.clear();
      for (int k = 0; k < n; ++k) {
        if (!peek().is_kw(kw("texture"))) {
          if (k == 0) break;  // a texture_map may follow instead
          fail(peek().range, fmt::format("'{}' takes {} textures: expected 'texture {{ ... }}'", w->word, n));
        }
        TextureValue entry = default_texture_;
        texture_block(entry);
        pat.map.push_back({static_cast<double>(k), std::move(entry)});
        accept_punct(',');
      }
    }
    return true;
  }
  if (t.is_kw(kw("texture_map"))) {
    skip();
    const Tok open = open_block("texture_map");
    std::vector<TexturePatternValue::Entry> out;
    for (;;) {
      const Tok e = peek();
      if (e.is_punct('}')) {
        skip();
        break;
      }
      if (e.is_end()) fail_unclosed(open, "texture_map");
      const Tok bracket =
          expect_punct('[', "expected '[' to start an entry of the texture_map, or '}' to close it");
      TexturePatternValue::Entry entry;
      // An average texture's entry may leave its weight out (1), as an average pigment's.
      const Tok first = peek();
      const bool average = p.kind == PatternKind::Average;
      const bool valued =
          !average ||
          starts_weight(first, first.is(ast::TokenKind::Identifier) ? symbols_.find(first.text) : nullptr);
      entry.value = valued ? read_float(average ? "the entry's weight (a float)" : "the entry's value (a float)") : 1.0;
      accept_punct(',');
      entry.texture = default_texture_;
      // An entry that gave up was passed over through the map's '}': the texture's items go on.
      if (!read_texture_body(bracket, entry.texture, unsupported, ']')) return true;
      out.push_back(std::move(entry));
      if (out.size() > kMaxMapEntries)
        fail(e.range, fmt::format("a texture_map holds at most {} entries", kMaxMapEntries));
    }
    if (out.empty()) fail(open.range, "a texture_map needs at least one entry");
    pat.map = std::move(out);
    return true;
  }
  // A warp povc lacks passes over the texture's rest.
  if (const PatternItem m = read_pattern_modifier(t, p, unsupported); m != PatternItem::None)
    return m == PatternItem::Read;
  if (auto x = read_transform_item()) {
    p.to_pattern = p.to_pattern * x->to_local;
    p.identity = false;
    return true;
  }
  if (t.is_kw(kw("pigment")) || t.is_kw(kw("finish")) || t.is_kw(kw("normal")))
    fail(t.range, fmt::format("a texture pattern takes no '{}': its textures have their own", t.text),
         "put it in the textures of the pattern's list or texture_map");
  return !other_item(Context::Texture, "texture", kTextureItems, unsupported, nullptr);
}

// `sky_sphere { [NAME] pigment { ... } ... transforms }`: its pigments, the first at the bottom;
// a declared sky_sphere's pigments and transform come first.
std::optional<SkySphereValue> Interpreter::read_sky_sphere_value(std::optional<Unsupported>& unsupported) {
  next();
  const Tok open = expect_punct('{', "expected '{' after 'sky_sphere'");
  SkySphereValue sky;
  bool first = true;
  read_block_items(open, "sky_sphere", kSkySphereItems, [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::SkySphere, kSkySphereItems, unsupported)) {
      if (*base) sky = std::get<Boxed<SkySphereValue>>((*base)->value);
      return true;
    }
    if (t.is_kw(kw("pigment"))) {
      skip();
      const Tok inner = open_block("pigment");
      PigmentValue p;
      read_pigment_body(inner, p, unsupported);
      sky.pigments.push_back(std::move(p));
      return true;
    }
    if (auto x = read_transform_item()) {
      sky.transform = then(sky.transform, *x);
      return true;
    }
    return !other_item(Context::Statement, "sky_sphere", kSkySphereItems, unsupported, &open);
  });
  if (unsupported) return std::nullopt;
  return sky;
}

void Interpreter::read_sky_sphere(std::optional<Unsupported>& unsupported) {
  const Tok keyword = peek();
  const std::optional<SkySphereValue> sky = read_sky_sphere_value(unsupported);
  if (!sky) return;
  if (sky->pigments.empty()) {
    warning(keyword.range, "this sky_sphere has no pigment: it is left out");
    return;
  }
  out_.set_sky_sphere(sky->pigments, sky->transform.to_local);
}

// The fog's turbulence items (POV-Ray's classic turbulence, made by the first of them); false if
// `t` is none of them.
bool Interpreter::read_fog_turbulence(const Tok& t, ir::Fog& fog) {
  if (!t.is(ast::TokenKind::Keyword)) return false;
  const What name{"a value after '{}'", t.text};
  switch (t.id) {
    case kw("turbulence"): {
      skip();
      const Value v = read_numeric({"the turbulence (a float or a vector)"});
      fog.turbulence = v.kind == NumKind::Float ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.c[2]);
      break;
    }
    case kw("octaves"): {
      skip();
      const double o = read_float(name);
      fog.octaves = std::isnan(o) ? 1 : static_cast<int>(std::clamp(o, 1.0, 10.0));
      break;
    }
    case kw("omega"):
      skip();
      fog.omega = static_cast<float>(read_float(name));
      break;
    case kw("lambda"):
      skip();
      fog.lambda = static_cast<float>(read_float(name));
      break;
    default: return false;
  }
  fog.turbulent = true;
  return true;
}

// `fog { [NAME] fog_type N distance D color C fog_offset O fog_alt A up V turbulence ... transforms }`.
std::optional<ir::Fog> Interpreter::read_fog_value(std::optional<Unsupported>& unsupported) {
  const Tok keyword = next();
  const Tok open = expect_punct('{', "expected '{' after 'fog'");
  ir::Fog fog;
  Xform xf;
  bool first = true;
  read_block_items(open, "fog", kFogItems, [&](const Tok& t) {
    // A declared fog to start from; a colour's name is the fog's colour.
    const Symbol* named_here = t.is(ast::TokenKind::Identifier) ? symbols_.find(t.text) : nullptr;
    if (named_here && kind_is_numeric(named_here->kind)) first = false;
    if (auto base = leading_base(t, first, Kind::Fog, kFogItems, unsupported)) {
      if (*base) fog = std::get<Boxed<ir::Fog>>((*base)->value);
      return true;
    }
    const What name{"a value after '{}'", t.text};
    if (read_fog_turbulence(t, fog)) return true;
    if (t.is(ast::TokenKind::Keyword)) {
      switch (t.id) {
        case kw("fog_type"): {
          skip();
          const Tok at = peek();
          const double v = read_float(name);
          if (v != 1 && v != 2) fail(at.range, fmt::format("the fog_type is 1 or 2, not {}", v));
          fog.type = static_cast<int>(v);
          return true;
        }
        case kw("distance"):
          skip();
          fog.distance = read_float(name);
          return true;
        case kw("fog_offset"):
          skip();
          fog.offset = read_float(name);
          return true;
        case kw("fog_alt"):
          skip();
          fog.alt = read_float(name);
          return true;
        case kw("turb_depth"):
          skip();
          fog.turb_depth = read_float(name);
          return true;
        case kw("up"): {
          skip();
          const Tok at = peek();
          const Vec3 up = read_vector(name);
          const double len = glm::length(up);
          if (!(len > 0) || !std::isfinite(len)) fail(at.range, "the fog's up vector must not be zero");
          fog.up = up / len;
          return true;
        }
        default: break;
      }
    }
    if (starts_colour_expression(t) || (t.is(ast::TokenKind::Identifier) && symbols_.find(t.text) &&
                                        kind_is_numeric(symbols_.find(t.text)->kind))) {
      const Colour c = read_colour("the fog's colour");
      fog.color = c.rgb();
      fog.filter = c.f;
      fog.transmit = c.t;
      return true;
    }
    if (auto x = read_transform_item()) {
      xf = then(xf, *x);
      return true;
    }
    return !other_item(Context::Statement, "fog", kFogItems, unsupported, &open);
  });
  if (unsupported) return std::nullopt;
  if (fog.type == 2 && fog.alt == 0) {
    error(keyword.range, "a ground fog (fog_type 2) needs a non-zero fog_alt");
    throw StatementFailed{};
  }
  // The fog's transforms turn its up vector.
  const Vec3 up(xf.to_world * glm::dvec4(fog.up, 0.0));
  if (glm::length(up) > 0) fog.up = glm::normalize(up);
  return fog;
}

void Interpreter::read_fog(std::optional<Unsupported>& unsupported) {
  if (const std::optional<ir::Fog> fog = read_fog_value(unsupported)) out_.add_fog(*fog);
}

void Interpreter::read_material_body(const Tok& open, TextureValue& texture, bool& has_texture,
                                     InteriorValue& interior, std::optional<Unsupported>& unsupported) {
  bool first = true;
  auto put_on = [&](TextureValue top, const SourceRange& where) {
    texture = has_texture ? lay(std::move(top), texture, where, unsupported) : std::move(top);
    has_texture = true;
  };
  read_block_items(open, "material", kMaterialItems, [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::Material, kMaterialItems, unsupported)) {
      if (*base) {
        const MaterialValue& m = std::get<Boxed<MaterialValue>>((*base)->value);
        if (m.has_texture) put_on(m.texture, t.range);
        interior = m.interior;
      }
      return true;
    }
    if (t.is_kw(kw("texture"))) {
      skip();
      const Tok inner = open_block("texture");
      TextureValue top = default_texture_;
      read_texture_body(inner, top, unsupported);
      put_on(std::move(top), t.range);
      return true;
    }
    if (t.is_kw(kw("interior"))) {
      skip();
      const Tok inner = open_block("interior");
      read_interior_body(inner, interior, unsupported);
      return true;
    }
    if (auto x = read_transform_item()) {
      if (has_texture) transform_texture(texture, x->to_local);
      return true;
    }
    return !other_item(Context::Material, "material", kMaterialItems, unsupported, &open);
  });
}

void Interpreter::read_interior_body(const Tok& open, InteriorValue& target,
                                     std::optional<Unsupported>& unsupported) {
  bool first = true;
  read_block_items(open, "interior", kInteriorItems, [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::Interior, kInteriorItems, unsupported)) {
      if (*base) target = std::get<InteriorValue>((*base)->value);
      return true;
    }
    if (t.is_kw(kw("ior"))) {
      skip();
      const Tok v = peek();
      const double ior = read_float("a value after 'ior'");
      if (!(ior > 0)) fail(v.range, fmt::format("the ior must be positive, not {}", ior));
      target.ior = ior;
      return true;
    }
    return !other_item(Context::Interior, "interior", kInteriorItems, unsupported, &open);
  });
}

}  // namespace povc::lower
