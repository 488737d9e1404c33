// lower/: pigments, finishes, textures and interiors: defaults, modify-in-place merging, reuse
// of declarations, the POV-Ray 3.1 finish ior, and the material they make.
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "lower/eval.h"
#include "lower/surface.h"
#include "lower/symbols.h"
#include "lower_test_ast.h"

using namespace povc;
using namespace povc::lower;
using namespace povc::test_ast;

namespace {

ast::ExprPtr rgb(ast::ExprPtr v) {
  return make({{}, ast::ColorLiteral{ast::ColorForm::Rgb, {}, std::move(v)}});
}
ast::ExprPtr rgbf(ast::ExprPtr v) {
  return make({{}, ast::ColorLiteral{ast::ColorForm::Rgbf, {}, std::move(v)}});
}
ast::Item item(ast::ExprPtr e, SourceRange r = {}) { return ast::Item{r, std::move(e)}; }
ast::Item item(double v, SourceRange r = {}) { return item(num(v, r), r); }

ast::Pigment pigment(ast::ExprPtr e, bool color_keyword = false) {
  ast::Pigment p;
  p.colors.push_back({{}, color_keyword, std::move(e)});
  return p;
}

struct Env {
  Diagnostics diags;
  Symbols symbols;
  Evaluator ev{symbols, diags};
  Env() { diags.add_file(std::make_shared<SourceFile>("test.pov", std::string(400, ' '))); }

  template <class V>
  void declare(const std::string& n, Kind k, V v, SourceRange r = {}) {
    Symbol s;
    s.kind = k;
    s.declared = r;
    s.value = std::move(v);
    symbols.declare(n, std::move(s));
  }
  size_t errors() const { return diags.error_count(); }
  size_t warnings() const { return diags.warning_count(); }
  const Diagnostic& last() const { return diags.all().back(); }
};

}  // namespace

TEST_CASE("lower surface: finish {} is exactly the default finish") {
  Env env;
  ast::Finish empty;
  auto f = eval_finish(env.ev, empty);
  REQUIRE(f);
  CHECK(*f == FinishValue{});
  // docs/SEMANTICS.md's table.
  CHECK(f->ambient == Vec3(0.1));
  CHECK(f->diffuse == 0.6);
  CHECK(f->phong == 0);
  CHECK(f->phong_size == 40);
  CHECK(f->specular == 0);
  CHECK(f->roughness == 0.05);
  CHECK(f->brilliance == 1);
  CHECK(f->metallic == 0);
  CHECK(f->reflection == Vec3(0.0));
  CHECK_FALSE(f->ior.has_value());

  const ir::Material m = make_material(TextureValue{}, InteriorValue{});
  CHECK(m.color == Vec3(0.0));  // default pigment: black
  CHECK(m.filter == 0);
  CHECK(m.transmit == 0);
  CHECK(m.ambient == Vec3(0.1));
  CHECK(m.diffuse == 0.6);
  CHECK(m.phong_size == 40);
  CHECK(m.roughness == 0.05);
  CHECK(m.ior == 1);
  CHECK(env.errors() == 0);
  CHECK(env.warnings() == 0);
}

TEST_CASE("lower surface: a second finish modifies the first; unwritten items keep their values") {
  Env env;
  FinishValue f;
  ast::Finish first;
  first.phong = item(1);
  first.phong_size = item(80);
  ast::Finish second;
  second.ambient = item(0.2);
  second.phong_size = item(20);
  CHECK(apply_finish(env.ev, first, f));
  CHECK(apply_finish(env.ev, second, f));
  CHECK(f.phong == 1);
  CHECK(f.phong_size == 20);
  CHECK(f.ambient == Vec3(0.2));
  CHECK(f.diffuse == 0.6);
}

TEST_CASE("lower surface: finish { NAME items } copies the declaration, then overrides it") {
  Env env;
  FinishValue shiny;
  shiny.phong = 0.9;
  shiny.diffuse = 0.3;
  env.declare("F_Shiny", Kind::Finish, shiny);
  FinishValue target;
  target.specular = 0.7;  // the object's finish so far: replaced by the copy
  ast::Finish f;
  f.base = ast::Ident{"F_Shiny", {}};
  f.phong = item(0.4);
  CHECK(apply_finish(env.ev, f, target));
  CHECK(target.phong == 0.4);
  CHECK(target.diffuse == 0.3);
  CHECK(target.specular == 0);
  // The declaration itself is unchanged.
  CHECK(std::get<FinishValue>(env.symbols.find("F_Shiny")->value).phong == 0.9);
}

TEST_CASE("lower surface: metallic, ambient and reflection forms") {
  Env env;
  ast::Finish f;
  f.metallic = ast::Metallic{{}, nullptr};
  f.ambient = item(rgb(vec(0.1, 0.2, 0.3)));
  f.reflection = item(0.25);
  auto v = eval_finish(env.ev, f);
  REQUIRE(v);
  CHECK(v->metallic == 1);  // bare metallic
  CHECK(v->ambient == Vec3(0.1, 0.2, 0.3));
  CHECK(v->reflection == Vec3(0.25));  // a float is grey

  ast::Finish g;
  g.metallic = ast::Metallic{{}, num(0.5)};
  g.reflection = item(rgb(vec(1, 0, 0)));
  auto w = eval_finish(env.ev, g);
  REQUIRE(w);
  CHECK(w->metallic == 0.5);
  CHECK(w->reflection == Vec3(1, 0, 0));
  CHECK(env.errors() == 0);
}

TEST_CASE("lower surface: ior in a finish sets the interior ior (POV-Ray 3.1 form), with a warning") {
  Env env;
  ast::Finish f;
  f.ior = item(1.5);
  TextureValue tex;
  CHECK(apply_finish(env.ev, f, tex.finish));
  CHECK(env.warnings() == 1);
  CHECK(make_material(tex, InteriorValue{}).ior == 1.5);
  // POV-Ray 3.7 promotes the finish's ior over the interior's.
  CHECK(make_material(tex, InteriorValue{1.33}).ior == 1.5);
  CHECK(make_material(TextureValue{}, InteriorValue{1.33}).ior == 1.33);
}

TEST_CASE("lower surface: ior must be positive") {
  Env env;
  ast::Interior i;
  i.ior = item(0, at(10, 11));
  InteriorValue iv;
  CHECK_FALSE(apply_interior(env.ev, i, iv));
  CHECK(env.last().message == "the ior must be positive, not 0");
  CHECK(env.last().range.begin == 10);
  ast::Finish f;
  f.ior = item(-1.5);
  FinishValue fv;
  CHECK_FALSE(apply_finish(env.ev, f, fv));
  CHECK(env.errors() == 2);
}

TEST_CASE("lower surface: interior { NAME ior F }") {
  Env env;
  env.declare("I_Glass", Kind::Interior, InteriorValue{1.5});
  ast::Interior i;
  i.base = ast::Ident{"I_Glass", {}};
  auto v = eval_interior(env.ev, i);
  REQUIRE(v);
  CHECK(v->ior == 1.5);
  ast::Interior j;
  j.base = ast::Ident{"I_Glass", {}};
  j.ior = item(1.6);
  CHECK(eval_interior(env.ev, j)->ior == 1.6);
}

TEST_CASE("lower surface: pigment colours, reused pigments and colour names") {
  Env env;
  env.declare("P_Red", Kind::Pigment, PigmentValue{{1, 0, 0, 0, 0}});
  env.declare("Green", Kind::Colour, Value::of_colour({0, 1, 0, 0, 0}));
  env.declare("F1", Kind::Finish, FinishValue{}, at(300, 302));

  PigmentValue p;
  CHECK(apply_pigment(env.ev, pigment(name("P_Red")), p));
  CHECK(p.colour == Colour{1, 0, 0, 0, 0});
  CHECK(apply_pigment(env.ev, pigment(name("Green")), p));
  CHECK(p.colour == Colour{0, 1, 0, 0, 0});
  CHECK(apply_pigment(env.ev, pigment(rgbf(vec(1, 1, 1, 0.5)), true), p));
  CHECK(p.colour == Colour{1, 1, 1, 0.5, 0});
  // A later colour in the same pigment replaces the earlier one.
  ast::Pigment two = pigment(rgb(vec(0.5, 0.5, 0.5)));
  two.colors.push_back({{}, true, name("Green")});
  CHECK(apply_pigment(env.ev, two, p));
  CHECK(p.colour == Colour{0, 1, 0, 0, 0});
  CHECK(env.errors() == 0);

  CHECK_FALSE(apply_pigment(env.ev, pigment(name("F1", at(20, 22))), p));
  CHECK(env.last().message == "expected a colour or a pigment but 'F1' is a finish");
  CHECK(env.last().range.begin == 20);
  REQUIRE(env.last().notes.size() == 1);
  CHECK(env.last().notes[0].range.begin == 300);
  // With the colour keyword, a pigment name is not a colour.
  CHECK_FALSE(apply_pigment(env.ev, pigment(name("P_Red"), true), p));
  CHECK(env.last().message == "expected a colour but 'P_Red' is a pigment");
  CHECK(env.errors() == 2);
}

TEST_CASE("lower surface: a float pigment colour sets filter and transmit too, with a warning") {
  Env env;
  PigmentValue p;
  CHECK(apply_pigment(env.ev, pigment(num(0.5), true), p));
  CHECK(p.colour == Colour{0.5, 0.5, 0.5, 0.5, 0.5});
  CHECK(env.warnings() == 1);
  REQUIRE(env.last().help.size() == 1);
  CHECK(env.last().help[0] == "write 'rgb 0.5' for a grey");
}

TEST_CASE("lower surface: texture { NAME pigment finish } starts from the declaration or the default") {
  Env env;
  TextureValue t_decl;
  t_decl.pigment.colour = {0, 0, 1, 0, 0};
  t_decl.finish.phong = 1;
  env.declare("T_Blue", Kind::Texture, t_decl);

  ast::Texture t;
  t.base = ast::Ident{"T_Blue", {}};
  ast::Finish f;
  f.ambient = item(0.3);
  t.items.emplace_back(std::move(f));
  auto v = eval_texture(env.ev, t);
  REQUIRE(v);
  CHECK(v->pigment.colour == Colour{0, 0, 1, 0, 0});
  CHECK(v->finish.phong == 1);
  CHECK(v->finish.ambient == Vec3(0.3));

  ast::Texture plain;
  plain.items.emplace_back(pigment(rgb(vec(1, 1, 0))));
  auto w = eval_texture(env.ev, plain);
  REQUIRE(w);
  CHECK(w->pigment.colour == Colour{1, 1, 0, 0, 0});
  CHECK(w->finish == FinishValue{});
  CHECK(env.errors() == 0);
}

TEST_CASE("lower surface: a reused name of the wrong kind, or undeclared") {
  Env env;
  env.declare("P_Red", Kind::Pigment, PigmentValue{{1, 0, 0, 0, 0}});
  ast::Finish f;
  f.base = ast::Ident{"P_Red", at(5, 10)};
  FinishValue fv;
  CHECK_FALSE(apply_finish(env.ev, f, fv));
  CHECK(env.last().message == "expected a finish but 'P_Red' is a pigment");
  ast::Texture t;
  t.base = ast::Ident{"T_Nope", at(30, 36)};
  TextureValue tv;
  CHECK_FALSE(apply_texture(env.ev, t, tv));
  CHECK(env.last().message == "undeclared identifier 'T_Nope'");
  CHECK(env.last().range.begin == 30);
  CHECK(env.errors() == 2);
}

TEST_CASE("lower surface: the material carries every channel and finish item") {
  TextureValue t;
  t.pigment.colour = {0.1, 0.2, 0.3, 0.4, 0.5};
  t.finish.ambient = Vec3(0.01, 0.02, 0.03);
  t.finish.diffuse = 0.7;
  t.finish.brilliance = 2;
  t.finish.phong = 0.8;
  t.finish.phong_size = 25;
  t.finish.specular = 0.3;
  t.finish.roughness = 0.01;
  t.finish.metallic = 1;
  t.finish.reflection = Vec3(0.5, 0.6, 0.7);
  const ir::Material m = make_material(t, InteriorValue{2.4});
  CHECK(m.color == Vec3(0.1, 0.2, 0.3));
  CHECK(m.filter == 0.4);
  CHECK(m.transmit == 0.5);
  CHECK(m.ambient == Vec3(0.01, 0.02, 0.03));
  CHECK(m.diffuse == 0.7);
  CHECK(m.brilliance == 2);
  CHECK(m.phong == 0.8);
  CHECK(m.phong_size == 25);
  CHECK(m.specular == 0.3);
  CHECK(m.roughness == 0.01);
  CHECK(m.metallic == 1);
  CHECK(m.reflection == Vec3(0.5, 0.6, 0.7));
  CHECK(m.ior == 2.4);
}
