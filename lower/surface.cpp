#include "lower/surface.h"

#include <fmt/format.h>

namespace povc::lower {

namespace {

// Looks a reused name up and checks its kind; reports and returns null otherwise (also for a
// name whose own declaration failed, silently).
const Symbol* find_base(Evaluator& ev, const ast::Ident& id, Kind want) {
  const Symbol* s = ev.symbols().find(id.name);
  if (!s) {
    ev.symbols().report_undeclared(ev.diags(), id.name, id.range);
    return nullptr;
  }
  if (s->kind == Kind::Invalid) return nullptr;
  if (s->kind != want) {
    ev.symbols().report_wrong_kind(ev.diags(), id.name, id.range, kind_phrase(want), *s);
    return nullptr;
  }
  return s;
}

template <class OptionalItem>
bool set_float(Evaluator& ev, const OptionalItem& item, double& target) {
  if (!item || !item->value) return true;
  auto v = ev.scalar(*item->value);
  if (!v) return false;
  target = *v;
  return true;
}

template <class OptionalItem>
bool set_grey_or_colour(Evaluator& ev, const OptionalItem& item, Vec3& target) {
  if (!item || !item->value) return true;
  auto v = ev.grey_or_colour(*item->value);
  if (!v) return false;
  target = *v;
  return true;
}

bool check_ior(Evaluator& ev, const ast::Item& item, double ior) {
  if (ior > 0) return true;
  ev.diags().error(item.value->range, fmt::format("the ior must be positive, not {}", ior));
  return false;
}

}  // namespace

bool apply_pigment(Evaluator& ev, const ast::Pigment& pigment, PigmentValue& target) {
  bool ok = true;
  for (const ast::PigmentColor& pc : pigment.colors) {
    if (!pc.value) continue;
    // `pigment { NAME }`: a declared pigment is reused; otherwise NAME must be a colour.
    if (const auto* n = std::get_if<ast::Name>(&pc.value->node); n && !pc.color_keyword) {
      const Symbol* s = ev.symbols().find(n->name);
      if (s && s->kind == Kind::Invalid) {
        ok = false;
        continue;
      }
      if (s && s->kind == Kind::Pigment) {
        target = std::get<PigmentValue>(s->value);
        continue;
      }
    }
    auto v = ev.value(*pc.value, pc.color_keyword ? "a colour" : "a colour or a pigment");
    if (!v) {
      ok = false;
      continue;
    }
    if (v->kind == NumKind::Float && v->c[0] != 0) {
      ev.diags()
          .warning(pc.value->range, fmt::format("a float used as a colour sets all five channels, filter and "
                                                "transmit too: this is rgbft <{0}, {0}, {0}, {0}, {0}>",
                                                v->c[0]))
          .with_help(fmt::format("write 'rgb {}' for a grey", v->c[0]));
    }
    target.colour = ev.to_colour(*v);
  }
  return ok;
}

bool apply_finish(Evaluator& ev, const ast::Finish& finish, FinishValue& target) {
  bool ok = true;
  if (finish.base) {
    if (const Symbol* s = find_base(ev, *finish.base, Kind::Finish)) {
      target = std::get<FinishValue>(s->value);
    } else {
      ok = false;
    }
  }
  ok &= set_grey_or_colour(ev, finish.ambient, target.ambient);
  ok &= set_float(ev, finish.diffuse, target.diffuse);
  ok &= set_float(ev, finish.brilliance, target.brilliance);
  ok &= set_float(ev, finish.phong, target.phong);
  ok &= set_float(ev, finish.phong_size, target.phong_size);
  ok &= set_float(ev, finish.specular, target.specular);
  if (finish.roughness && finish.roughness->value) {
    if (auto v = ev.scalar(*finish.roughness->value)) {
      if (*v == 0) ev.diags().warning(finish.roughness->value->range, "zero roughness used");
      target.roughness = *v;
    } else {
      ok = false;
    }
  }
  if (finish.metallic) {
    if (!finish.metallic->amount) {
      target.metallic = 1;  // bare `metallic`
    } else if (auto v = ev.scalar(*finish.metallic->amount)) {
      target.metallic = *v;
    } else {
      ok = false;
    }
  }
  ok &= set_grey_or_colour(ev, finish.reflection, target.reflection);
  if (finish.refraction && finish.refraction->value) {
    if (auto v = ev.scalar(*finish.refraction->value)) {
      target.refraction = *v;
      if (*v == 1) {
        ev.diags()
            .warning(finish.refraction->range,
                     "'refraction' in a finish is POV-Ray 3.1 syntax, not needed any more")
            .with_help("a transparent pigment and 'interior { ior F }' are enough for refraction");
      } else {
        // The IR has no place for it yet: POV-Ray 3.7 multiplies the light through the surface
        // (and its shadow filtering) by this value.
        ev.diags()
            .warning(
                finish.refraction->range,
                fmt::format("povc ignores 'refraction {}' (POV-Ray 3.1 syntax); POV-Ray 3.7 scales the light "
                            "passing through the surface by it",
                            *v))
            .with_help("use the pigment's filter and transmit to control how much light passes through");
      }
    } else {
      ok = false;
    }
  }
  if (finish.ior && finish.ior->value) {
    if (auto v = ev.scalar(*finish.ior->value)) {
      if (check_ior(ev, *finish.ior, *v)) {
        target.ior = *v;
        ev.diags()
            .warning(finish.ior->range,
                     "'ior' in a finish is POV-Ray 3.1 syntax; it sets the object's interior ior")
            .with_help(fmt::format("write 'interior {{ ior {} }}'", *v));
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
  }
  return ok;
}

bool apply_interior(Evaluator& ev, const ast::Interior& interior, InteriorValue& target) {
  bool ok = true;
  if (interior.base) {
    if (const Symbol* s = find_base(ev, *interior.base, Kind::Interior)) {
      target = std::get<InteriorValue>(s->value);
    } else {
      ok = false;
    }
  }
  if (interior.ior && interior.ior->value) {
    if (auto v = ev.scalar(*interior.ior->value)) {
      if (check_ior(ev, *interior.ior, *v)) {
        target.ior = *v;
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
  }
  return ok;
}

bool apply_texture(Evaluator& ev, const ast::Texture& texture, TextureValue& target) {
  bool ok = true;
  if (texture.base) {
    if (const Symbol* s = find_base(ev, *texture.base, Kind::Texture)) {
      target = std::get<TextureValue>(s->value);
    } else {
      ok = false;
    }
  }
  for (const auto& item : texture.items) {
    if (const auto* p = std::get_if<ast::Pigment>(&item)) {
      ok &= apply_pigment(ev, *p, target.pigment);
    } else {
      ok &= apply_finish(ev, std::get<ast::Finish>(item), target.finish);
    }
  }
  return ok;
}

std::optional<PigmentValue> eval_pigment(Evaluator& ev, const ast::Pigment& pigment) {
  PigmentValue out;
  if (!apply_pigment(ev, pigment, out)) return std::nullopt;
  return out;
}

std::optional<FinishValue> eval_finish(Evaluator& ev, const ast::Finish& finish) {
  FinishValue out;
  if (!apply_finish(ev, finish, out)) return std::nullopt;
  return out;
}

std::optional<TextureValue> eval_texture(Evaluator& ev, const ast::Texture& texture) {
  TextureValue out;
  if (!apply_texture(ev, texture, out)) return std::nullopt;
  return out;
}

std::optional<InteriorValue> eval_interior(Evaluator& ev, const ast::Interior& interior) {
  InteriorValue out;
  if (!apply_interior(ev, interior, out)) return std::nullopt;
  return out;
}

ir::Material make_material(const TextureValue& texture, const InteriorValue& interior) {
  ir::Material m;
  const Colour& c = texture.pigment.colour;
  m.color = c.rgb();
  m.filter = c.f;
  m.transmit = c.t;
  const FinishValue& f = texture.finish;
  m.ambient = f.ambient;
  m.diffuse = f.diffuse;
  m.brilliance = f.brilliance;
  m.phong = f.phong;
  m.phong_size = f.phong_size;
  m.specular = f.specular;
  m.roughness = f.roughness;
  m.metallic = f.metallic;
  m.reflection = f.reflection;
  m.ior = f.ior ? *f.ior : interior.ior.value_or(1.0);
  return m;
}

}  // namespace povc::lower
