// Pigments, finishes, textures and interiors, with POV-Ray's modify-in-place semantics: an item
// changes what the target has so far, and `pigment { NAME ... }`, `finish { NAME ... }`,
// `texture { NAME ... }`, `interior { NAME ... }` start from a copy of the declaration. Each
// reader starts after the block's '{' and reads through its '}'.
#include <fmt/format.h>

#include "grammar/keywords.h"
#include "lower/features.h"
#include "lower/interp.h"

namespace povc::lower {

using grammar::kw;

namespace {

constexpr std::string_view kPigmentItems[] = {"color", "colour", "rgb",   "rgbf", "rgbt",   "rgbft",
                                              "srgb",  "red",    "green", "blue", "filter", "transmit"};
constexpr std::string_view kFinishItems[] = {"ambient",    "diffuse",    "brilliance", "phong",
                                             "phong_size", "specular",   "roughness",  "metallic",
                                             "reflection", "refraction", "ior"};
constexpr std::string_view kTextureItems[] = {"pigment", "finish", "normal", "translate",
                                              "rotate",  "scale",  "matrix"};
constexpr std::string_view kInteriorItems[] = {"ior"};

bool starts_colour_expression(const Tok& t) {
  if (t.is(ast::TokenKind::Number) || t.is_punct('<') || t.is_punct('(') || t.is_punct('-') ||
      t.is_punct('+'))
    return true;
  return t.is(ast::TokenKind::Keyword) && grammar::is_colour_keyword(t.id);
}

}  // namespace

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

void Interpreter::read_pigment_body(const Tok& open, PigmentValue& target,
                                    std::optional<Unsupported>& unsupported) {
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
  read_block_items(open, "pigment", kPigmentItems, [&](const Tok& t) {
    if (t.is(ast::TokenKind::Identifier)) {
      // A declared pigment, or a colour expression (which may go on: `Red * 0.5`).
      const Expr e = read_expression("a colour or a pigment");
      one_colour(e.range);
      if (e.other && e.other->kind == Kind::Pigment) {
        target = std::get<PigmentValue>(e.other->value);
        return true;
      }
      if (e.other) fail_other(e, "a colour or a pigment");
      if (e.is_string) fail(e.range, "expected a colour or a pigment but this is a string");
      target.colour = to_colour(e.num);
      colour_at = e.range;
      return true;
    }
    if (starts_colour_expression(t)) {
      target.colour = read_colour("a colour");
      const SourceRange here{t.range.file, t.range.begin, last_range_.end};
      one_colour(here);
      colour_at = here;
      return true;
    }
    if (read_transform_item()) return true;  // a plain colour is the same wherever it is moved
    return !other_item(Context::Pigment, "pigment", kPigmentItems, unsupported, &open);
  });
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
        if (at_punct('{')) {
          // 3.7's block form: only `reflection { C }` (one colour, no modifier) means the plain one.
          const Tok open = next();
          const Vec3 c = grey_or_colour("the reflection colour");
          accept_punct(',');
          if (!at_punct('}')) {
            if (!unsupported)
              unsupported =
                  Unsupported{"'reflection { ... }' with a range, fresnel, falloff, exponent or metallic",
                              open.range,
                              {}};
            skip_block_rest();
            return true;
          }
          skip();
          target.reflection = c;
          return true;
        }
        target.reflection = grey_or_colour("a colour or a float after 'reflection'");
        return true;
      }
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

void Interpreter::read_texture_body(const Tok& open, TextureValue& target,
                                    std::optional<Unsupported>& unsupported) {
  bool first = true;
  read_block_items(open, "texture", kTextureItems, [&](const Tok& t) {
    if (auto base = leading_base(t, first, Kind::Texture, kTextureItems, unsupported)) {
      if (*base) target = std::get<Boxed<TextureValue>>((*base)->value);
      return true;
    }
    if (t.is_kw(kw("pigment"))) {
      skip();
      const Tok inner = open_block("pigment");
      read_pigment_body(inner, target.pigment, unsupported);
      return true;
    }
    if (t.is_kw(kw("finish"))) {
      skip();
      const Tok inner = open_block("finish");
      read_finish_body(inner, target.finish, unsupported);
      return true;
    }
    if (read_transform_item()) return true;  // plain colours look the same however moved
    return !other_item(Context::Texture, "texture", kTextureItems, unsupported, &open);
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
