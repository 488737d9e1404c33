// The scene's statements: objects, light sources, the camera, global_settings, background and
// #default, read one at a time; a statement with an error is reported and dropped, and reading
// goes on with the next one, so that one run reports every error.
#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/camera.h"
#include "lower/features.h"
#include "lower/interp.h"
#include "lower/transform.h"

namespace povc::lower {

using grammar::kw;

namespace {

constexpr std::string_view kStatements[] = {
    "sphere",          "box",    "cylinder", "cone",         "plane",           "quadric",   "triangle",
    "smooth_triangle", "object", "camera",   "light_source", "global_settings", "background"};
constexpr std::string_view kCameraItems[] = {
    "location",    "look_at",      "up",        "right",  "direction", "sky",   "angle",
    "perspective", "orthographic", "translate", "rotate", "scale",     "matrix"};
constexpr std::string_view kLightItems[] = {"color",
                                            "colour",
                                            "rgb",
                                            "rgbf",
                                            "rgbt",
                                            "rgbft",
                                            "red",
                                            "green",
                                            "blue",
                                            "translate",
                                            "rotate",
                                            "scale",
                                            "matrix",
                                            "shadowless",
                                            "spotlight",
                                            "cylinder",
                                            "parallel",
                                            "point_at",
                                            "radius",
                                            "falloff",
                                            "tightness",
                                            "fade_distance",
                                            "fade_power",
                                            "area_light",
                                            "adaptive",
                                            "jitter",
                                            "circular",
                                            "orient",
                                            "looks_like",
                                            "media_interaction",
                                            "media_attenuation"};
constexpr std::string_view kGlobalItems[] = {"ambient_light", "max_trace_level", "adc_bailout", "noise_generator",
                                             "assumed_gamma", "charset", "number_of_waves", "irid_wavelength"};
constexpr std::string_view kBackgroundItems[] = {"color", "colour", "rgb",  "rgbf",   "rgbt",    "rgbft",
                                                 "red",   "green",  "blue", "filter", "transmit"};

constexpr double kPiOver180 = 3.1415926535897932384626 / 180.0;

bool is_statement_start(const ast::Token& t) {
  if (t.kind == ast::TokenKind::Directive || t.kind == ast::TokenKind::End) return true;
  if (t.kind != ast::TokenKind::Keyword) return false;
  const std::string_view w = grammar::keyword_text(t.id);
  return std::find(std::begin(kStatements), std::end(kStatements), w) != std::end(kStatements);
}

}  // namespace

bool Interpreter::statement() {
  // Where the statement starts, to go back to if it fails: before the directives ahead of it
  // (one of them may fail), then at its first token (which may be in an include file they opened).
  size_t frames = frames_.size();
  size_t scopes = symbols_.depth();
  size_t controls = controls_.size();
  uint32_t start = frames_.back().pos;
  try {
    const Tok t = peek();
    if (t.is_end()) return false;
    frames = frames_.size();
    scopes = symbols_.depth();
    controls = controls_.size();
    start = frames_.back().pos;
    if (t.is_punct('}')) {
      fail(t.range, "unexpected '}' at top level: there is no open block to close");
    }
    if (t.is(ast::TokenKind::Identifier)) {
      Symbol* s = symbols_.find(&slot_here(t));
      if (s && s->kind == Kind::Macro) {
        skip();
        call_macro(t, *std::get<std::shared_ptr<const MacroDef>>(s->value));
        return true;  // its body's statements are read by the loop
      }
      std::string help = fmt::format("to place a declared object, write object {{ {} }}", t.text);
      if (!s && raw_next_is_punct('(')) {
        const std::string near = symbols_.nearest(t.text);
        fail(t.range, fmt::format("unknown macro '{}'", t.text),
             near.empty() ? "a macro is declared with #macro Name (...) ... #end before it is called"
                          : fmt::format("did you mean '{}'?", near));
      }
      if (!s) {
        if (auto k = grammar::nearest_keyword(t.text, kStatements)) {
          fail(t.range, fmt::format("unknown keyword '{}' at top level", t.text),
               fmt::format("did you mean '{}'?", *k));
        }
      }
      fail(t.range,
           fmt::format(
               "unexpected name '{}' at top level: expected a statement: an object, light_source, camera, "
               "global_settings, background or #declare",
               t.text),
           help);
    }
    if (!t.is(ast::TokenKind::Keyword)) {
      fail(t.range,
           fmt::format("unexpected {} at top level: expected a statement: an object, light_source, camera, "
                       "global_settings, background or #declare",
                       describe(t)));
    }
    // POV-Ray 1's directives without their '#' (`default { ... }`), which POV-Ray 3.7 still reads.
    switch (t.id) {
      case kw("declare"):
      case kw("local"):
      case kw("default"):
      case kw("include"):
      case kw("version"):
      case kw("undef"): {
        warning(t.range, fmt::format("'{0}' should be written '#{0}'", t.text));
        if (t.id == kw("declare") || t.id == kw("local")) {
          run_declare(t.id == kw("local"));
        } else if (t.id == kw("default")) {
          run_default();
        } else if (t.id == kw("include")) {
          run_include();
        } else if (t.id == kw("version")) {
          run_version();
        } else {
          run_undef();
        }
        return true;
      }
      default: break;
    }
    std::optional<Unsupported> unsupported;
    SinkScope sink(*this, unsupported);
    switch (t.id) {
      case kw("camera"): {
        if (camera_range_) {
          warning(t.range, "this camera replaces the earlier one: the last camera wins")
              .with_note(*camera_range_, "the earlier camera is here");
        }
        camera_range_ = t.range;
        auto spec = read_camera(unsupported);
        if (unsupported) break;
        if (spec) {
          const size_t before = diags_.error_count();
          if (auto cam = resolve_camera(*spec, diags_)) out_.set_camera(*cam);
          errors_ += diags_.error_count() - before;
        }
        break;
      }
      case kw("light_source"): {
        auto light = read_light(unsupported);
        if (light && !unsupported) add_light(*light);
        break;
      }
      case kw("global_settings"): read_global_settings(unsupported); break;
      case kw("background"): read_background(unsupported); break;
      case kw("sky_sphere"): read_sky_sphere(unsupported); break;
      case kw("fog"): read_fog(unsupported); break;
      default:
        if (starts_object(t)) {
          object_statement(unsupported);
          break;
        }
        if (const Feature* f = find_feature(Context::Statement, t.id)) {
          skip();
          if (at_punct('{')) skip_balanced();
          unsupported = Unsupported{std::string(f->what), t.range, {}};
          break;
        }
        {
          std::string help;
          if (auto k = grammar::nearest_keyword(t.text, kStatements); k && *k != t.text)
            help = fmt::format("did you mean '{}'?", *k);
          fail(t.range,
               fmt::format("'{}' cannot start a statement: expected an object, light_source, camera, "
                           "global_settings, background or #declare",
                           t.text),
               help);
        }
    }
    if (unsupported) report_unsupported(*unsupported);
  } catch (const StatementFailed&) {
    recover(frames, scopes, controls, start, 0);
  } catch (const BlockLeftOpen&) {
    // Back to the statement's frame, where the statement that turned up is read next.
    while (frames_.size() > frames) pop_frame();
    while (symbols_.depth() > scopes) symbols_.pop_scope();
    controls_.resize(std::min(controls_.size(), controls));
  }
  return true;
}

void Interpreter::report_unsupported(const Unsupported& u) {
  Diagnostic& d = error(u.where, fmt::format("{} is not supported by povc yet", u.feature));
  for (auto it = u.trail.rbegin(); it != u.trail.rend(); ++it) d.with_note(it->range, it->message);
  d.with_help("povc reads the part of POV-Ray 3.7's language listed in docs/LANGUAGE.md");
}

// After a failed statement: back to the frame it started in, and on past the statement.
void Interpreter::recover(size_t frames, size_t scopes, size_t controls, uint32_t start, uint32_t) {
  while (frames_.size() > frames) pop_frame();
  while (symbols_.depth() > scopes) symbols_.pop_scope();
  controls_.resize(std::min(controls_.size(), controls));
  Frame& f = frames_.back();
  const auto& tokens = f.file->tokens;
  if (start + 1 < tokens.size() && tokens[start + 1].kind == ast::TokenKind::Punct &&
      tokens[start + 1].id == '{' && tokens[start + 1].link != ast::kNoLink &&
      tokens[start + 1].link < f.end) {
    f.pos = std::max(f.pos, tokens[start + 1].link + 1);
    return;
  }
  // No block to skip: on to the next token that can start a statement, past the failure.
  uint32_t p = std::max(f.pos, start + 1);
  int depth = 0;
  for (; p < f.end; ++p) {
    const ast::Token& t = tokens[p];
    if (t.kind == ast::TokenKind::Punct && t.id == '{') ++depth;
    if (t.kind == ast::TokenKind::Punct && t.id == '}') {
      if (depth > 0) --depth;
      continue;
    }
    if (depth == 0 && is_statement_start(t)) break;
  }
  f.pos = p;
}

void Interpreter::object_statement(std::optional<Unsupported>& unsupported) {
  auto obj = read_object(unsupported);
  if (!obj || unsupported) return;
  add_scene_object(std::move(*obj));
}

void Interpreter::add_scene_object(std::optional<ObjectValue> obj) {
  if (obj->csg || obj->clips || obj->bounds) {
    place_object(*obj);
    return;
  }
  if (!obj->has_texture) {
    obj->texture = default_texture_;  // the default texture is attached where the object is placed
  }
  if (!object_in_range(*obj)) return;
  clamp_surface(obj->texture, obj->interior, obj->origin);
  out_.add_object(*obj);
}

// ---- lights ----------------------------------------------------------------------------------------

std::optional<LightValue> Interpreter::read_light(std::optional<Unsupported>& unsupported) {
  const Tok k = next();
  const Tok open = open_block("light_source");
  LightValue light;
  light.origin = k.range;
  const Tok first = peek();
  bool positioned = false;
  if (first.is(ast::TokenKind::Identifier)) {
    const Symbol* s = symbols_.find(first.text);
    if (s && (s->kind == Kind::Light || s->kind == Kind::Unsupported)) {
      skip();
      if (Symbol* base = block_base(first, Kind::Light, unsupported))
        light = std::get<Boxed<LightValue>>(base->value);
      positioned = true;
    }
  }
  if (!positioned) {
    if (first.is_punct('}') || first.is_kw(kw("color")) || first.is_kw(kw("colour")) ||
        first.is_kw(kw("rgb")))
      fail(first.range, "expected the position of the light_source (a vector such as <10, 10, -10>)",
           "a light is written light_source { <x, y, z> color rgb <r, g, b> }");
    light.position = read_vector("the position of the light_source (a vector such as <10, 10, -10>)");
    accept_punct(',');
  }
  Xform x;
  ir::Light& l = light.light;
  // Points and axes get the light's transforms once they are all read.
  Vec3 point_at = l.point_at, axis1 = l.axis1, axis2 = l.axis2;
  std::optional<ObjectValue> looks_like;
  Xform after_looks_like;  // the light's transforms written after it
  read_block_items(open, "light_source", kLightItems, [&](const Tok& t) {
    if (auto item = read_transform_item()) {
      x = then(x, *item);
      if (looks_like) after_looks_like = then(after_looks_like, *item);
      return true;
    }
    if (starts_colour_item(t)) {
      light.colour = read_colour("the colour of the light");
      light.coloured = true;
      return true;
    }
    if (!t.is(ast::TokenKind::Keyword))
      return !other_item(Context::Light, "light_source", kLightItems, unsupported, &open);
    auto value = [&](std::string_view what) {
      skip();
      return read_float({"a value after '{}'", what});
    };
    auto needs_kind = [&](std::string_view what) {
      if (l.kind == ir::LightKind::Point) {
        skip();  // so that reading goes on after it
        fail(t.range, fmt::format("'{}' is only for a spotlight or a cylinder light", what),
             "write 'spotlight' or 'cylinder' before it: they reset radius, falloff and tightness");
      }
    };
    auto flag = [&]() {
      skip();
      return optional_float_follows() ? read_float({"a value after '{}'", t.text}) > 0 : true;
    };
    switch (t.id) {
      case kw("shadowless"):
        skip();
        l.shadowless = true;
        return true;
      case kw("parallel"):
        skip();
        l.parallel = true;
        return true;
      case kw("spotlight"):
        skip();
        l.kind = ir::LightKind::Spot;  // POV-Ray's defaults: radius 30, falloff 45, tightness 0
        l.radius = std::cos(30 * kPiOver180);
        l.falloff = std::cos(45 * kPiOver180);
        l.tightness = 0;
        return true;
      case kw("cylinder"):
        skip();
        l.kind = ir::LightKind::Cylinder;  // radius 0.75, falloff 1, tightness 0, and parallel
        l.radius = 0.75;
        l.falloff = 1;
        l.tightness = 0;
        l.parallel = true;
        return true;
      case kw("point_at"):
        skip();
        if (l.kind == ir::LightKind::Point && !l.parallel)
          fail(t.range, "'point_at' is only for a spotlight, a cylinder or a parallel light",
               "write 'spotlight', 'cylinder' or 'parallel' before it");
        point_at = read_vector("the point a light points at (a vector)");
        return true;
      case kw("tightness"):
        needs_kind("tightness");
        l.tightness = value("tightness");
        return true;
      case kw("radius"): {
        needs_kind("radius");
        const double r = value("radius");
        l.radius = l.kind == ir::LightKind::Spot ? std::cos(r * kPiOver180) : r;
        return true;
      }
      case kw("falloff"): {
        needs_kind("falloff");
        const double f = value("falloff");
        l.falloff = l.kind == ir::LightKind::Spot ? std::cos(f * kPiOver180) : f;
        return true;
      }
      case kw("fade_distance"): l.fade_distance = value("fade_distance"); return true;
      case kw("fade_power"): l.fade_power = value("fade_power"); return true;
      case kw("area_light"): {
        skip();
        l.area = true;
        axis1 = read_vector("the first axis of the area_light (a vector)");
        accept_punct(',');
        axis2 = read_vector("the second axis of the area_light (a vector)");
        accept_punct(',');
        const Tok n1 = peek();
        const double s1 = read_float("the number of lights along the first axis");
        accept_punct(',');
        const Tok n2 = peek();
        const double s2 = read_float("the number of lights along the second axis");
        for (auto [v, at] : {std::pair{s1, n1}, std::pair{s2, n2}}) {
          if (!(v >= 1 && v <= 1024))
            fail(at.range, fmt::format("an area_light has from 1 to 1024 lights along each axis, not {}", v));
        }
        l.size1 = static_cast<int>(s1);
        l.size2 = static_cast<int>(s2);
        return true;
      }
      case kw("adaptive"): {
        const Tok at = peek();
        const double a = value("adaptive");
        l.adaptive = static_cast<int>(std::clamp(a, -1e9, 1e9));
        (void)at;
        return true;
      }
      case kw("jitter"):
        skip();
        if (!jitter_warned_) {
          jitter_warned_ = true;
          warning(t.range,
                  "povc does not jitter area lights: their points stay on the grid, as with "
                  "POV-Ray's jitter off, so that every render is the same");
        }
        return true;
      case kw("circular"):
        skip();
        if (!l.area) warning(t.range, "'circular' only affects an area_light");
        l.circular = true;
        return true;
      case kw("orient"):
        skip();
        if (!l.area) warning(t.range, "'orient' only affects an area_light");
        l.orient = true;
        return true;
      case kw("looks_like"): {
        skip();
        const Tok lopen = open_block("looks_like");
        auto shape = read_object_reference_or_inline(unsupported);
        expect_punct('}', {"expected '}}' to close the looks_like"});
        (void)lopen;
        if (shape) {
          // At the light's place so far; the transforms written after it move both.
          transform_object(*shape, translation(transform_point(x.to_world, light.position)));
          after_looks_like = Xform{};
          looks_like = std::move(*shape);
        }
        return true;
      }
      case kw("media_interaction"): l.media_interaction = flag(); return true;
      case kw("media_attenuation"): l.media_attenuation = flag(); return true;
      default: break;
    }
    return !other_item(Context::Light, "light_source", kLightItems, unsupported, &open);
  });
  if (l.circular && l.area && (l.size1 <= 1 || l.size2 <= 1))
    fail(k.range, "a circular area_light needs more than 1 light along each axis");
  if (looks_like) {
    transform_object(*looks_like, after_looks_like);
    looks_like->no_shadow = true;
    light.looks_like = std::make_shared<const ObjectValue>(std::move(*looks_like));
  }
  light.position = transform_point(x.to_world, light.position);
  l.point_at = transform_point(x.to_world, point_at);
  l.axis1 = transform_direction(x.to_world, axis1);
  l.axis2 = transform_direction(x.to_world, axis2);
  return light;
}

bool Interpreter::starts_colour_item(const Tok& t) {
  if (t.is(ast::TokenKind::Number) || t.is_punct('<') || t.is_punct('(') || t.is_punct('-')) return true;
  if (t.is(ast::TokenKind::Identifier)) {
    const Symbol* s = symbols_.find(t.text);
    return s && kind_is_numeric(s->kind);  // an undeclared one is reported as a misspelled keyword
  }
  return t.is(ast::TokenKind::Keyword) && grammar::is_colour_keyword(t.id);
}

void Interpreter::add_light(const LightValue& light) {
  ir::Light out;
  out = light.light;
  out.origin = light.origin;
  out.position = light.position;
  // POV-Ray: the direction is normalised only when it has a length.
  out.direction = out.point_at - out.position;
  if (const double len = glm::length(out.direction); len > 1e-10) out.direction /= len;
  out.color = light.colour.rgb();
  if (!light.coloured && options_.compat == ir::Compat::Povray37) {
    // POV-Ray 3.7.0.10 gives a light written without a colour none at all: black. The
    // assignment rules keep SEMANTICS.md's white.
    out.color = Vec3(0.0);
    warning(light.origin,
            "this light_source has no colour: as in POV-Ray 3.7, it is black and lights nothing")
        .with_help("write 'color rgb 1' for a white light");
  }
  if (!std::isfinite(out.position.x) || !std::isfinite(out.position.y) || !std::isfinite(out.position.z)) {
    error(light.origin, "the position of this light_source is not finite");
    return;
  }
  if (!light_in_range(out)) return;
  out_.add_light(out);
  if (light.looks_like) add_scene_object(*light.looks_like);
}

// ---- the camera ------------------------------------------------------------------------------------

std::optional<CameraSpec> Interpreter::read_camera(std::optional<Unsupported>& unsupported) {
  const Tok k = next();
  const Tok open = open_block("camera");
  CameraSpec spec;
  const Tok first = peek();
  if (first.is(ast::TokenKind::Identifier) && symbols_.find(first.text)) {
    skip();
    if (Symbol* base = block_base(first, Kind::Camera, unsupported))
      spec = std::get<Boxed<CameraSpec>>(base->value);
  }
  read_block_items(open, "camera", kCameraItems, [&](const Tok& t) {
    if (auto x = read_transform_item()) {
      spec.transforms.push_back(*x);
      return true;
    }
    auto vec_item = [&](std::optional<Located<Vec3>>& slot) {
      skip();
      const Vec3 value = read_vector({"a value after '{}'", t.text});
      slot = Located<Vec3>{value, {t.range.file, t.range.begin, last_range_.end}};
      return true;
    };
    if (t.is(ast::TokenKind::Keyword)) {
      switch (t.id) {
        case kw("location"): return vec_item(spec.location);
        case kw("look_at"): return vec_item(spec.look_at);
        case kw("up"): return vec_item(spec.up);
        case kw("right"): return vec_item(spec.right);
        case kw("direction"): return vec_item(spec.direction);
        case kw("sky"): return vec_item(spec.sky);
        case kw("angle"): {
          skip();
          // An orthographic camera's angle may be bare: 0, the size from the look_at distance alone.
          const double a = spec.projection == ir::Projection::Orthographic && !optional_float_follows()
                               ? 0.0
                               : read_float("a value after 'angle'");
          spec.angle = Located<double>{a, {t.range.file, t.range.begin, last_range_.end}};
          if (spec.projection == ir::Projection::Spherical) {
            // angle H [, V]: V is half of H unless given.
            const bool comma = accept_punct(',');
            if (comma || optional_float_follows())
              spec.v_angle = read_float("the vertical angle of a spherical camera");
            else
              spec.v_angle = a / 2;
          }
          return true;
        }
        case kw("perspective"):
          skip();
          spec.projection = ir::Projection::Perspective;
          return true;
        case kw("orthographic"):
          skip();
          spec.projection = ir::Projection::Orthographic;
          return true;
        case kw("fisheye"):
          skip();
          spec.projection = ir::Projection::Fisheye;
          return true;
        case kw("ultra_wide_angle"):
          skip();
          spec.projection = ir::Projection::UltraWideAngle;
          return true;
        case kw("omnimax"):
          skip();
          spec.projection = ir::Projection::Omnimax;
          return true;
        case kw("panoramic"):
          skip();
          spec.projection = ir::Projection::Panoramic;
          return true;
        case kw("spherical"):
          skip();
          spec.projection = ir::Projection::Spherical;
          return true;
        case kw("cylinder"): {
          skip();
          const Tok n = peek();
          const double c = read_float("the kind of cylinder camera (1, 2, 3 or 4)");
          if (c != 1 && c != 2 && c != 3 && c != 4)
            fail(n.range, fmt::format("a cylinder camera is of kind 1, 2, 3 or 4, not {}", c));
          spec.projection = static_cast<ir::Projection>(static_cast<int>(ir::Projection::Cylinder1) +
                                                        static_cast<int>(c) - 1);
          return true;
        }
        default: break;
      }
    }
    return !other_item(Context::Camera, "camera", kCameraItems, unsupported, &open);
  });
  spec.range = {k.range.file, k.range.begin, last_range_.end};
  return spec;
}

// ---- settings -------------------------------------------------------------------------------------

void Interpreter::read_global_settings(std::optional<Unsupported>& unsupported) {
  next();
  const Tok open = open_block("global_settings");
  read_block_items(open, "global_settings", kGlobalItems, [&](const Tok& t) {
    if (t.is(ast::TokenKind::Keyword)) {
      switch (t.id) {
        case kw("ambient_light"): {
          skip();
          out_.set_ambient_light(read_colour("a colour or a float after 'ambient_light'", true).rgb());
          return true;
        }
        case kw("max_trace_level"): {
          skip();
          const Tok v = peek();
          const double d = read_float("a value after 'max_trace_level'");
          int n = static_cast<int>(std::clamp(d, -1e9, 1e9));
          if (n < 1) {
            warning(v.range, fmt::format("max_trace_level {} is less than 1; 1 is used", d));
            n = 1;
          }
          // POV-Ray 3.7 caps it so too (its statistics print "Max Level: 1/256").
          if (n > 256) {
            warning(v.range,
                    fmt::format("max_trace_level {} is more than 256; 256 is used, as in POV-Ray 3.7", d));
            n = 256;
          }
          out_.set_max_trace_level(n);
          return true;
        }
        case kw("charset"): {
          // How a text's string is read (POV-Ray's sys is its platform's text, UTF-8 here).
          skip();
          const Tok w = next();
          if (w.is_kw(kw("ascii"))) {
            utf8_strings_ = false;
          } else if (w.is_kw(kw("utf8")) || w.is_kw(kw("sys"))) {
            utf8_strings_ = true;
          } else {
            fail(w.range,
                 fmt::format("expected ascii, utf8 or sys after 'charset' but found {}", describe(w)));
          }
          return true;
        }
        case kw("number_of_waves"): {
          skip();
          const Tok v = peek();
          const double n = read_float("a value after 'number_of_waves'");
          // POV-Ray refuses 0; povc bounds the work of a ripples or waves normal too.
          if (!(n >= 1 && n <= 100000))
            fail(v.range, fmt::format("the number_of_waves is 1 to 100000, not {}", n));
          out_.set_number_of_waves(static_cast<int>(n));
          return true;
        }
        case kw("irid_wavelength"): {
          skip();
          out_.set_irid_wavelength(read_vector("a vector after 'irid_wavelength'"));
          return true;
        }
        case kw("noise_generator"): {
          skip();
          const Tok v = peek();
          const double g = read_float("a value after 'noise_generator'");
          if (!(g == 1 || g == 2 || g == 3))
            fail(v.range, fmt::format("the noise_generator is 1, 2 or 3, not {}", g));
          out_.set_noise_generator(static_cast<int>(g));
          return true;
        }
        case kw("adc_bailout"): {
          skip();
          const Tok v = peek();
          double d = read_float("a value after 'adc_bailout'");
          if (!(d >= 0)) {
            warning(v.range,
                    fmt::format("adc_bailout {} is less than 0; 0 is used (every ray is followed)", d));
            d = 0;
          } else if (d > 1) {
            warning(v.range, fmt::format("adc_bailout {} is more than 1: no reflected or refracted ray is "
                                         "followed",
                                         d))
                .with_help("a ray is followed while its weight, at most 1, is at least adc_bailout");
          }
          out_.set_adc_bailout(d);
          return true;
        }
        case kw("assumed_gamma"): {
          skip();
          const Tok v = peek();
          const double g = read_float("a value after 'assumed_gamma'");
          const SourceRange where{t.range.file, t.range.begin, last_range_.end};
          if (g > 0 && std::isfinite(g)) {
            // The images' working gamma (lower/image_map.cpp); the assignment's rules are linear.
            assumed_gamma_ = options_.compat == ir::Compat::Povray37 ? g : 1.0;
            gamma_mode_36_ = version_ < 3.7;
          }
          if (!(g > 0) || !std::isfinite(g)) {
            error(v.range, fmt::format("assumed_gamma must be a positive number, not {}", g));
          } else if (options_.compat == ir::Compat::Povray37) {
            // POV-Ray 3.7 renders in linear colour and writes each channel raised to the power
            // assumed_gamma / File_Gamma; povc's files have the gamma 1.
            out_.set_output_gamma(g);
          } else if (g != 1) {
            warning(where, fmt::format("the assignment's rules render in linear colour: assumed_gamma {} is "
                                       "treated as 1",
                                       g))
                .with_help("--compat povray37 writes the picture POV-Ray would");
          }
          return true;
        }
        default: break;
      }
    }
    return !other_item(Context::Global, "global_settings", kGlobalItems, unsupported, &open);
  });
}

void Interpreter::read_background(std::optional<Unsupported>& unsupported) {
  next();
  expect_punct('{', "expected '{' after 'background'");
  const Tok t = peek();
  if (t.is_punct('}')) fail(t.range, "expected a colour in background (such as rgb <0.2, 0.3, 0.8>)");
  if (!starts_colour_item(t) && t.is(ast::TokenKind::Identifier) == false) {
    other_item(Context::Statement, "background", kBackgroundItems, unsupported);
  }
  if (t.is(ast::TokenKind::Identifier) && symbols_.find(t.text) == nullptr) {
    if (auto k = grammar::nearest_keyword(t.text, kBackgroundItems)) {
      fail(t.range, fmt::format("unknown keyword '{}' in background", t.text),
           fmt::format("did you mean '{}'?", *k));
    }
  }
  const Colour c = read_colour("a colour in background (such as rgb <0.2, 0.3, 0.8>)");
  const Tok close = peek();
  if (!close.is_punct('}')) {
    fail(close.range,
         fmt::format("unexpected {} in background: expected '}}' to close the background", describe(close)));
  }
  skip();
  out_.set_background(c.rgb());
}

void Interpreter::run_default() {
  take_directive();
  const Tok open = open_block("#default");
  for (;;) {
    const Tok t = peek();
    if (t.is_punct('}')) {
      skip();
      return;
    }
    if (t.is_end()) fail_unclosed(open, "#default");
    std::optional<Unsupported> unsupported;
    if (t.is_kw(kw("texture"))) {
      skip();
      const Tok open = open_block("texture");
      TextureValue tex = default_texture_;
      read_texture_body(open, tex, unsupported);
      if (!unsupported) default_texture_ = tex;
    } else if (t.is_kw(kw("pigment"))) {
      skip();
      const Tok open = open_block("pigment");
      PigmentValue p = default_texture_.pigment;
      read_pigment_body(open, p, unsupported);
      if (!unsupported) default_texture_.pigment = p;
    } else if (t.is_kw(kw("finish"))) {
      skip();
      const Tok open = open_block("finish");
      FinishValue f = default_texture_.finish;
      read_finish_body(open, f, unsupported);
      if (!unsupported) default_texture_.finish = f;
    } else if (t.is_kw(kw("normal"))) {
      skip();
      const Tok open = open_block("normal");
      std::shared_ptr<const NormalValue> n = default_texture_.normal;
      read_normal_body(open, n, unsupported, true);
      if (!unsupported) default_texture_.normal = n;
    } else {
      fail(t.range,
           fmt::format("expected texture, pigment, finish or normal in #default but found {}", describe(t)));
    }
    if (unsupported) report_unsupported(*unsupported);
  }
}

void Interpreter::finish() {
  if (!version_seen_) {
    // POV-Ray 3.7 warns after parsing; povc says it once too (the scene reads as 3.62 until then).
  }
}

}  // namespace povc::lower
