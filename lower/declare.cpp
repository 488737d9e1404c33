// #declare and #local, and what may stand on the right of their '=' (POV-Ray's RVALUE): a
// number or string expression, a colour, an array, or one of the scene's pieces. The first token
// decides which, as in POV-Ray.
#include <fmt/format.h>

#include "grammar/keywords.h"
#include "lower/features.h"
#include "lower/interp.h"

namespace povc::lower {

using grammar::kw;

namespace {

Symbol numeric_symbol(const Value& v, SourceRange where) {
  Symbol s;
  s.kind = kind_of(v);
  s.value = v;
  s.declared = where;
  return s;
}

Symbol unsupported_symbol(Unsupported u) {
  Symbol s;
  s.kind = Kind::Unsupported;
  s.declared = u.where;
  s.value = std::move(u);
  return s;
}

Symbol map_symbol(Kind kind, MapValue map) {
  Symbol s;
  s.kind = kind;
  s.value = Boxed<MapValue>(std::move(map));
  return s;
}

// A copy of an array, its elements copied too (arrays of arrays included).
std::shared_ptr<ArrayValue> copy_array(const ArrayValue& a) {
  auto out = std::make_shared<ArrayValue>();
  out->sizes = a.sizes;
  out->elements.reserve(a.elements.size());
  for (const auto& e : a.elements) {
    if (!e) {
      out->elements.emplace_back();
      continue;
    }
    auto copy = std::make_shared<Symbol>(*e);
    if (copy->kind == Kind::Array)
      copy->value = copy_array(*std::get<std::shared_ptr<ArrayValue>>(copy->value));
    out->elements.push_back(std::move(copy));
  }
  return out;
}

// A colour keyword other than the colour forms (rgb, ...), which start an expression.
bool is_colour_start(const Tok& t) {
  return t.kind == ast::TokenKind::Keyword && grammar::is_colour_keyword(t.id) &&
         !grammar::is_colour_form_keyword(t.id);
}

}  // namespace

Symbol Interpreter::read_rvalue() {
  const Tok t = peek();
  std::optional<Unsupported> unsupported;
  SinkScope sink(*this, unsupported);
  auto finish = [&](Symbol s) {
    if (unsupported) return unsupported_symbol(*unsupported);
    s.declared = t.range;
    return s;
  };
  if (t.is(ast::TokenKind::Identifier)) {
    Symbol* s = symbols_.find(&slot_here(t));
    if (s && s->kind == Kind::Macro) {
      skip();
      call_macro(t, *std::get<std::shared_ptr<const MacroDef>>(s->value));
      return read_rvalue();  // what the macro's body gives
    }
  }
  if (t.is(ast::TokenKind::Keyword)) {
    if (is_colour_start(t)) {
      Value v = Value::of_colour(read_colour("a colour"));
      if (unsupported) return unsupported_symbol(*unsupported);
      return numeric_symbol(v, t.range);
    }
    if (t.id == kw("array")) return read_array();
    if (starts_object(t)) {
      auto obj = read_object(unsupported);
      Symbol s;
      s.kind = obj ? Kind::Object : Kind::Invalid;
      if (obj) s.value = std::make_shared<const ObjectValue>(std::move(*obj));
      return finish(std::move(s));
    }
    switch (t.id) {
      case kw("pigment"): {
        skip();
        const Tok open = open_block("pigment");
        PigmentValue p = default_texture_.pigment;
        read_pigment_body(open, p, unsupported);
        Symbol s;
        s.kind = Kind::Pigment;
        s.value = p;
        return finish(std::move(s));
      }
      case kw("finish"): {
        skip();
        const Tok open = open_block("finish");
        FinishValue f = default_texture_.finish;
        read_finish_body(open, f, unsupported);
        Symbol s;
        s.kind = Kind::Finish;
        s.value = f;
        return finish(std::move(s));
      }
      case kw("texture"): {
        TextureValue tex = default_texture_;
        int layers = 0;
        // A layered texture: `texture { ... } texture { ... }`, each over the ones before, looked
        // for without running the directives after the first one (they may use the texture).
        while (raw_is_kw(kw("texture"))) {
          const Tok k = next();
          const Tok open = open_block("texture");
          TextureValue layer = default_texture_;
          read_texture_body(open, layer, unsupported);
          tex = ++layers == 1 ? std::move(layer) : lay(std::move(layer), tex, k.range, unsupported);
        }
        Symbol s;
        s.kind = Kind::Texture;
        s.value = tex;
        return finish(std::move(s));
      }
      case kw("normal"): {
        skip();
        const Tok open = open_block("normal");
        std::shared_ptr<const NormalValue> n = default_texture_.normal;
        read_normal_body(open, n, unsupported);
        Symbol s;
        s.kind = Kind::Normal;
        s.value = n;
        return finish(std::move(s));
      }
      case kw("interior"): {
        skip();
        const Tok open = open_block("interior");
        InteriorValue i;
        read_interior_body(open, i, unsupported);
        Symbol s;
        s.kind = Kind::Interior;
        s.value = i;
        return finish(std::move(s));
      }
      case kw("material"): {
        skip();
        const Tok open = open_block("material");
        MaterialValue m;
        read_material_body(open, m.texture, m.has_texture, m.interior, unsupported);
        Symbol s;
        s.kind = Kind::Material;
        s.value = Boxed<MaterialValue>(std::move(m));
        return finish(std::move(s));
      }
      case kw("color_map"):
      case kw("colour_map"): {
        skip();
        MapValue m;
        read_colour_map(m.entries, unsupported);
        return finish(map_symbol(Kind::ColourMap, std::move(m)));
      }
      case kw("pigment_map"): {
        skip();
        MapValue m;
        read_pigment_map(m.entries, unsupported);
        return finish(map_symbol(Kind::PigmentMap, std::move(m)));
      }
      case kw("sky_sphere"): {
        auto sky = read_sky_sphere_value(unsupported);
        Symbol s;
        s.kind = sky ? Kind::SkySphere : Kind::Invalid;
        if (sky) s.value = Boxed<SkySphereValue>(std::move(*sky));
        return finish(std::move(s));
      }
      case kw("fog"): {
        auto fog = read_fog_value(unsupported);
        Symbol s;
        s.kind = fog ? Kind::Fog : Kind::Invalid;
        if (fog) s.value = Boxed<ir::Fog>(*fog);
        return finish(std::move(s));
      }
      case kw("function"): {
        skip();
        auto f = read_function(t, unsupported);
        Symbol s;
        s.kind = Kind::Function;
        s.value = std::move(f);
        return finish(std::move(s));
      }
      case kw("transform"): {
        skip();
        Symbol s;
        s.kind = Kind::Transform;
        s.value = read_transform_block();
        return finish(std::move(s));
      }
      case kw("light_source"): {
        auto light = read_light(unsupported);
        Symbol s;
        s.kind = light ? Kind::Light : Kind::Invalid;
        if (light) s.value = *light;
        return finish(std::move(s));
      }
      case kw("camera"): {
        auto cam = read_camera(unsupported);
        Symbol s;
        s.kind = cam ? Kind::Camera : Kind::Invalid;
        if (cam) s.value = *cam;
        return finish(std::move(s));
      }
      default: break;
    }
    if (const Feature* f = find_feature(Context::Value, t.id)) {
      // A value povc does not have yet (a normal, a colour_map, a function ...): skipped whole.
      skip();
      if (at_punct('(')) skip_balanced();  // function (x, y, z) { ... }
      if (at_punct('{')) skip_balanced();
      return unsupported_symbol({std::string(f->what), t.range, {}});
    }
  }
  const Expr e = read_expression(
      "a value to declare: a float, vector, colour, string, pigment, finish, texture, "
      "interior, object or another value");
  if (unsupported) return unsupported_symbol(*unsupported);
  if (e.other) {
    // A name of a scene piece, an array or a file: copied whole (an array is a value: the copy
    // is a new array).
    Symbol copy = *e.other;
    if (copy.kind == Kind::Array) copy.value = copy_array(*std::get<std::shared_ptr<ArrayValue>>(copy.value));
    return copy;
  }
  if (e.is_string) {
    Symbol s;
    s.kind = Kind::String;
    s.value = e.str;
    s.declared = t.range;
    return s;
  }
  Value v = e.num;
  // `Colour red 1`: an expression followed by channel items.
  if (is_colour_start(peek())) {
    Colour c = to_colour(v);
    for (;;) {
      const Tok ch = peek();
      if (!ch.is_kw(kw("red")) && !ch.is_kw(kw("green")) && !ch.is_kw(kw("blue")) &&
          !ch.is_kw(kw("filter")) && !ch.is_kw(kw("transmit")))
        break;
      skip();
      const double x = read_float({"a value after '{}'", ch.text});
      double* slots[] = {&c.r, &c.g, &c.b, &c.f, &c.t};
      const int index = ch.id == kw("red")      ? 0
                        : ch.id == kw("green")  ? 1
                        : ch.id == kw("blue")   ? 2
                        : ch.id == kw("filter") ? 3
                                                : 4;
      *slots[index] = x;
    }
    v = Value::of_colour(c);
  }
  if (unsupported) return unsupported_symbol(*unsupported);
  return numeric_symbol(v, t.range);
}

// `array [N]... [{ item, ... }]`: N up to five dimensions; an initializer's items are rvalues,
// nested braces for each further dimension.
Symbol Interpreter::read_array() {
  const Tok k = next();
  auto array = std::make_shared<ArrayValue>();
  // Each dimension, and the initializer, is looked for as written: looking through the stream
  // would run the directives after the declaration, which may use the array.
  while (raw_is_punct('[')) {
    const Tok open = next();
    const double n = read_float("the size of the array (a float)");
    const Tok close = expect_punct(']', "expected ']' after the size of the array");
    const int size = builtins::to_int(n);
    if (size < 1)
      fail({open.range.file, open.range.begin, close.range.end},
           fmt::format("an array's size must be at least 1, not {}", n));
    array->sizes.push_back(size);
    if (array->sizes.size() > 5) fail(open.range, "an array has at most 5 dimensions");
  }
  if (array->sizes.empty()) fail_expected("expected '[' and the size of the array after 'array'");
  size_t total = 1;
  for (int s : array->sizes) {
    total *= static_cast<size_t>(s);
    if (total > (size_t{1} << 27)) fail(k.range, "this array is too large (more than 134 million elements)");
  }
  array->elements.resize(total);
  if (raw_is_punct('{')) {
    size_t next_index = 0;
    read_array_items(*array, 0, next_index);
  }
  Symbol s;
  s.kind = Kind::Array;
  s.declared = k.range;
  s.value = std::move(array);
  return s;
}

void Interpreter::read_array_items(ArrayValue& array, size_t dim, size_t& index) {
  const Tok open =
      expect_punct('{', fmt::format("expected '{{' for the items of dimension {} of the array", dim + 1));
  const int count = array.sizes[dim];
  for (int i = 0; i < count; ++i) {
    if (dim + 1 < array.sizes.size()) {
      read_array_items(array, dim + 1, index);
    } else {
      auto item = std::make_shared<Symbol>(read_rvalue());
      if (index > 0) {
        const Symbol* first = array.elements[0].get();
        auto wildcard = [](Kind k) { return k == Kind::Invalid || k == Kind::Unsupported; };
        if (first && first->kind != item->kind && !wildcard(item->kind) && !wildcard(first->kind) &&
            !(kind_is_numeric(first->kind) && kind_is_numeric(item->kind))) {
          fail(item->declared, fmt::format("this item is {} but the array's items are {}",
                                           kind_phrase(item->kind), kind_phrase(first->kind)));
        }
      }
      array.elements[index++] = std::move(item);
    }
    // The commas between items are optional, as in POV-Ray; a last one may follow.
    accept_punct(',');
    if (i + 1 < count && at_punct('}'))
      fail(peek().range, fmt::format("this array dimension has {} items, but {} are declared", i + 1, count));
  }
  if (!at_punct('}')) {
    if (at_punct(',')) skip();
    fail(peek().range, fmt::format("too many items: this array dimension has {} items", count));
  }
  skip();
  (void)open;
}

void Interpreter::run_declare(bool local) {
  const Tok hash = take_directive();
  // The scope the name goes in is the directive's, whatever its value runs (`#local V = M()`
  // where the macro's body ends `Q;`: the ';' is read inside the macro).
  const size_t depth = symbols_.depth();
  if (accept_kw(kw("deprecated"))) {
    accept_kw(kw("once"));
    if (peek().is(ast::TokenKind::String)) skip();
  }
  // The name's slot, cached by the name's token when it is read as written.
  Symbols::Slot** cached = nullptr;
  if (plain()) cached = &token_slot(frames_.back().file, frames_.back().pos);
  const Tok name = next();
  if (!name.is(ast::TokenKind::Identifier)) {
    fail(name.range,
         name.is(ast::TokenKind::Keyword)
             ? fmt::format("'{}' is a keyword of the language and cannot be declared", name.text)
             : fmt::format("expected a name after '{}' but found {}", hash.text, describe(name)),
         "a name is a letter or '_' followed by letters, digits or '_', and not a keyword");
  }
  Symbol* target = nullptr;
  if (at_punct('[')) {
    Symbol* array = symbols_.find(name.text);
    if (!array || array->kind != Kind::Array) {
      fail(name.range,
           fmt::format("'{}' is not an array, so '{}[...]' cannot be declared", name.text, name.text));
    }
    target = array_element(*array, name, ElementUse::Assign);
  }
  expect_punct('=', {"expected '=' after the declared name '{}'", name.text});
  // The value made in place (a symbol is costly to move).
  Symbol value = [&] {
    try {
      return read_rvalue();
    } catch (const StatementFailed&) {
      // Its uses are not reported again.
      Symbol invalid;
      invalid.declared = name.range;
      if (target) {
        *target = invalid;
      } else {
        symbols_.declare(slot_of(cached, name.text), name.text, std::move(invalid), local, depth);
      }
      throw;
    }
  }();
  value.declared = name.range;
  const bool numeric = kind_is_numeric(value.kind);
  // Stored before the ';' is looked for: looking runs the directives that follow, which may use it.
  if (target) {
    *target = std::move(value);
  } else {
    symbols_.declare(slot_of(cached, name.text), name.text, std::move(value), local, depth);
  }
  const SourceRange value_end = last_range_;
  if (!accept_punct_here(';') && numeric && version_ >= 3.5) {
    warning(value_end,
            fmt::format("a ';' is needed after the value of '{}' (POV-Ray 3.7 stops here)", name.text))
        .with_help("#declare and #local of a float, a vector or a colour end with ';'");
  }
  symbols_.note_declaration(diags_, name.text, name.range);
}

}  // namespace povc::lower
