// lower/: whole scenes, parsed from text and lowered: names, reuse, settings, lights, cameras,
// pigments, shared finishes and world boxes, and every semantic error of a run reported together.
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "ast/diagnostics.h"
#include "lower/compile.h"

using namespace povc;

namespace {

struct Run {
  Diagnostics diags;
  std::optional<ir::Scene> scene;
  std::shared_ptr<const SourceFile> file;

  size_t errors() const { return diags.error_count(); }
  size_t warnings() const { return diags.warning_count(); }
  // The diagnostics' messages with line:col, one per line, in the order reported.
  std::string listing() const {
    std::string out;
    for (const Diagnostic& d : diags.all()) {
      const LineCol lc = file->locate(d.range.begin);
      out += std::to_string(lc.line) + ":" + std::to_string(lc.col) + ": " +
             (d.severity == Severity::Error ? "error: " : "warning: ") + d.message + "\n";
    }
    return out;
  }
  const Diagnostic* find(const std::string& message) const {
    for (const Diagnostic& d : diags.all()) {
      if (d.message == message) return &d;
    }
    return nullptr;
  }
};

std::unique_ptr<Run> run(const std::string& text, lower::CompileOptions options = {}) {
  auto r = std::make_unique<Run>();
  options.standard_includes = false;
  r->scene = lower::compile_text("test.pov", text, options, r->diags).scene;
  r->file = std::make_shared<SourceFile>("test.pov", text);
  return r;
}

void check_vec(const ir::Vec3& v, double x, double y, double z) {
  CHECK(v.x == doctest::Approx(x));
  CHECK(v.y == doctest::Approx(y));
  CHECK(v.z == doctest::Approx(z));
}

ir::Vec3 to_world(const ir::Object& o, ir::Vec3 p) {
  return ir::Vec3(o.transform->to_world * glm::dvec4(p, 1.0));
}

// Object k's whole surface: its own pigment with its shared finish.
ir::Material material_of(const ir::Scene& s, uint32_t k) {
  const ir::Object& o = s.objects[k];
  return {o.pigment, ir::finish_of(s, o)};
}

}  // namespace

TEST_CASE("lower scene: every name error of a run is reported, at its position") {
  auto r =
      run("#declare Radius = 1;\n"
          "sphere { <0,0,0>, Radus pigment { Red } }\n"
          "box { 0, 1 finish { F_Nope } }\n"
          "sphere { 0, Radius }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->errors() == 3);
  CHECK(r->listing() ==
        "2:19: error: undeclared identifier 'Radus'\n"
        "2:35: error: undeclared identifier 'Red'\n"
        "3:21: error: undeclared identifier 'F_Nope'\n");
  const Diagnostic* d = r->find("undeclared identifier 'Radus'");
  REQUIRE(d);
  REQUIRE(d->help.size() == 1);
  CHECK(d->help[0] == "did you mean 'Radius'?");
}

TEST_CASE("lower scene: a name used before its declaration is undeclared there, with a note") {
  auto r =
      run("sphere { 0, R }\n"
          "#declare R = 1;\n"
          "sphere { 0, R }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->errors() == 1);
  CHECK(r->listing() == "1:13: error: undeclared identifier 'R'\n");
  const Diagnostic* d = r->find("undeclared identifier 'R'");
  REQUIRE(d);
  REQUIRE(d->notes.size() == 1);
  CHECK(r->file->locate(d->notes[0].range.begin).line == 2);
}

TEST_CASE("lower scene: a later declaration's note replaces the suggestion and names the first one") {
  auto r =
      run("#declare Radius = 1;\n"
          "#declare Self = Self + 1;\n"
          "sphere { 0, Radiuz }\n"
          "#declare Radiuz = 2;\n"
          "#declare Radiuz = 3;\n");
  CHECK(r->listing() ==
        "2:17: error: undeclared identifier 'Self'\n"
        "3:13: error: undeclared identifier 'Radiuz'\n");
  // A name used in its own declaration is not "declared after its use".
  const Diagnostic* self = r->find("undeclared identifier 'Self'");
  REQUIRE(self);
  CHECK(self->notes.empty());
  // 'Radius' is close, but the user meant the 'Radiuz' declared on line 4 (not on line 5).
  const Diagnostic* d = r->find("undeclared identifier 'Radiuz'");
  REQUIRE(d);
  CHECK(d->help.empty());
  REQUIRE(d->notes.size() == 1);
  CHECK(d->notes[0].message == "'Radiuz' is declared here, after its use");
  CHECK(r->file->locate(d->notes[0].range.begin).line == 4);
}

TEST_CASE("lower scene: a name of the wrong kind names both kinds") {
  auto r =
      run("#declare F1 = finish { phong 1 }\n"
          "#declare P1 = pigment { color rgb <1,0,0> }\n"
          "sphere { 0, 1 pigment { color F1 } }\n"
          "sphere { 0, 1 finish { P1 } }\n"
          "sphere { 0, F1 }\n"
          "object { P1 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "3:31: error: expected a colour but 'F1' is a finish\n"
        "4:24: error: expected a finish but 'P1' is a pigment\n"
        "5:13: error: expected a float but 'F1' is a finish\n"
        "6:10: error: expected an object but 'P1' is a pigment\n");
}

TEST_CASE("lower scene: a redeclaration replaces the name from there on") {
  auto r =
      run("#declare R = 1;\n"
          "sphere { 0, R }\n"
          "#declare R = 2;\n"
          "sphere { 0, R }\n"
          "#local R = 3;\n"
          "sphere { 0, R }\n");
  REQUIRE(r->scene);
  REQUIRE(r->scene->objects.size() == 3);
  CHECK(std::get<ir::Sphere>(r->scene->objects[0].shape).radius == 1);
  CHECK(std::get<ir::Sphere>(r->scene->objects[1].shape).radius == 2);
  CHECK(std::get<ir::Sphere>(r->scene->objects[2].shape).radius == 3);
}

TEST_CASE("lower scene: object { NAME } copies the object, its transforms first, its material modified") {
  auto r =
      run("#declare S = sphere { 0, 1 pigment { rgb <1,0,0> } finish { diffuse 0.3 } translate x }\n"
          "object { S translate y finish { phong 1 } }\n"
          "object { S }\n");
  REQUIRE(r->scene);
  const auto& objs = r->scene->objects;
  REQUIRE(objs.size() == 2);
  check_vec(to_world(objs[0], {0, 0, 0}), 1, 1, 0);
  check_vec(to_world(objs[1], {0, 0, 0}), 1, 0, 0);
  const ir::Material m0 = material_of(*r->scene, 0);
  const ir::Material m1 = material_of(*r->scene, 1);
  check_vec(m0.color, 1, 0, 0);
  CHECK(m0.diffuse == 0.3);
  CHECK(m0.phong == 1);
  // The declaration is unchanged by the first use.
  CHECK(m1.phong == 0);
  CHECK(m1.diffuse == 0.3);
}

TEST_CASE("lower scene: object { OBJECT modifiers } wraps an inline object") {
  auto r = run("object { sphere { 0, 1 scale 2 } translate <0,0,5> pigment { rgb 1 } }\n");
  REQUIRE(r->scene);
  REQUIRE(r->scene->objects.size() == 1);
  check_vec(to_world(r->scene->objects[0], {1, 0, 0}), 2, 0, 5);
  check_vec(r->scene->objects[0].pigment.color, 1, 1, 1);
}

TEST_CASE("lower scene: surface items in written order") {
  auto r =
      run("#declare F_Base = finish { ambient 0.2 phong 0.5 }\n"
          "sphere { 0, 1 finish { phong 1 } finish { diffuse 0.9 } }\n"
          "sphere { 0, 1 finish { F_Base phong 1 } }\n"
          "sphere { 0, 1 pigment { rgb 1 } texture { finish { phong 1 } } }\n"
          "sphere { 0, 1 texture { pigment { rgb <0,0,1> } } finish { phong 0.25 } }\n"
          "sphere { 0, 1 finish { metallic } }\n");
  REQUIRE(r->scene);
  const auto& s = *r->scene;
  REQUIRE(s.objects.size() == 5);
  auto mat = [&](uint32_t i) { return material_of(s, i); };
  CHECK(mat(0).phong == 1);
  CHECK(mat(0).diffuse == 0.9);
  check_vec(mat(1).ambient, 0.2, 0.2, 0.2);
  CHECK(mat(1).phong == 1);
  // texture {} starts from the default texture: its black pigment hides the white one.
  check_vec(mat(2).color, 0, 0, 0);
  CHECK(mat(2).phong == 1);
  // A finish after a texture modifies that texture.
  check_vec(mat(3).color, 0, 0, 1);
  CHECK(mat(3).phong == 0.25);
  CHECK(mat(4).metallic == 1);
}

TEST_CASE("lower scene: the POV-Ray 3.1 finish ior becomes the interior ior") {
  auto r =
      run("sphere { 0, 1 pigment { rgbf <1,1,1,0.9> } finish { ior 1.5 } }\n"
          "sphere { 0, 1 interior { ior 1.33 } }\n"
          "sphere { 0, 1 }\n");
  REQUIRE(r->scene);
  const auto& s = *r->scene;
  CHECK(s.finishes[s.objects[0].finish].ior == 1.5);
  CHECK(s.finishes[s.objects[1].finish].ior == 1.33);
  CHECK(s.finishes[s.objects[2].finish].ior == 1);
  CHECK(r->warnings() == 1);
}

TEST_CASE("lower scene: finishes are shared by objects with the same one, whatever their pigments") {
  auto r =
      run("sphere { 0, 1 pigment { rgb <1,0,0> } finish { phong 0.5 } }\n"
          "box { 0, 1 pigment { color green 1 } finish { phong 0.5 diffuse 0.6 } }\n"
          "sphere { 0, 1 pigment { rgb <1,0,0> } finish { phong 0.25 } }\n"
          "sphere { 0, 1 pigment { rgb <1,0,0> } interior { ior 1.5 } finish { phong 0.5 } }\n");
  REQUIRE(r->scene);
  const auto& s = *r->scene;
  // The interior's ior is part of the finish: the last object's differs from the first's.
  CHECK(s.finishes.size() == 3);
  CHECK(s.objects[0].finish == s.objects[1].finish);
  CHECK(s.objects[0].finish != s.objects[2].finish);
  CHECK(s.objects[0].finish != s.objects[3].finish);
  // Each object keeps its own pigment.
  check_vec(s.objects[0].pigment.color, 1, 0, 0);
  check_vec(s.objects[1].pigment.color, 0, 1, 0);
}

TEST_CASE("lower scene: finishes stay shared and in first-use order past many distinct ones") {
  // Enough distinct finishes to grow the deduplication table several times, each used twice.
  std::string text;
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < 1000; ++i) {
      text += "sphere { 0, 1 finish { phong " + std::to_string(i) + " } }\n";
    }
  }
  auto r = run(text);
  REQUIRE(r->scene);
  const auto& s = *r->scene;
  REQUIRE(s.objects.size() == 2000);
  CHECK(s.finishes.size() == 1000);
  bool ok = true;
  for (uint32_t i = 0; i < 1000; ++i) {
    ok = ok && s.objects[i].finish == i && s.objects[i + 1000].finish == i && s.finishes[i].phong == i;
  }
  CHECK(ok);
}

TEST_CASE("lower scene: past 4,096 distinct finishes, the first ones are still shared, later ones not") {
  // The deduplication lists the first 4,096 distinct finishes only (lower.cpp, FinishTable):
  // 4,200 distinct ones, then a repeat of the first (shared) and of the last (a copy).
  std::string text;
  for (int i = 0; i < 4200; ++i) text += "sphere { 0, 1 finish { phong " + std::to_string(i) + " } }\n";
  text += "sphere { 0, 1 finish { phong 0 } }\nsphere { 0, 1 finish { phong 4199 } }\n";
  auto r = run(text);
  REQUIRE(r->scene);
  const auto& s = *r->scene;
  REQUIRE(s.objects.size() == 4202);
  CHECK(s.finishes.size() == 4201);
  CHECK(s.objects[4200].finish == 0);
  CHECK(s.objects[4201].finish == 4200);
  CHECK(s.finishes[4200].phong == 4199);
}

TEST_CASE("lower scene: -0 and 0 make different finishes (finishes are compared by their bits)") {
  auto r = run("sphere { 0, 1 finish { phong -0 } }\nsphere { 0, 1 finish { phong 0 } }\n");
  REQUIRE(r->scene);
  CHECK(r->scene->finishes.size() == 2);
}

TEST_CASE("lower scene: literal vectors with signs, and their general forms, give the same values") {
  auto r =
      run("sphere { <-1, +2, -3.5>, 1 }\nsphere { <-1, 2, -(3.5)>, 1 }\nsphere { -2, 1 }\n"
          "sphere { 0, 1 translate <0, -0, 0> }\nsphere { 0, 1 }\n");
  REQUIRE(r->scene);
  const auto& o = r->scene->objects;
  REQUIRE(o.size() == 5);
  for (int i = 0; i < 2; ++i) check_vec(std::get<ir::Sphere>(o[i].shape).center, -1, 2, -3.5);
  check_vec(std::get<ir::Sphere>(o[2].shape).center, -2, -2, -2);
  CHECK(o[3].transform->identity);  // a translation by <0, -0, 0> is still the identity
  CHECK(o[4].transform->identity);
}

TEST_CASE("lower scene: the modifiers of a failed inner object are checked on a fresh object") {
  // The inner sphere fails but had a texture: the outer transparent texture is not 'layered'.
  auto r = run("object { sphere { 0, -1 texture { pigment { rgb 1 } } } texture { pigment { rgbt 1 } } }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->errors() == 1);
  CHECK(r->warnings() == 0);
}

TEST_CASE("lower scene: shapes, finiteness and world boxes") {
  auto r =
      run("sphere { <1,2,3>, 1 }\n"
          "sphere { 0, 1 scale 2 translate <1,0,0> }\n"
          "box { <1,1,1>, <-1,0,2> }\n"
          "plane { <0,2,0>, 3 }\n"
          "cone { 0, 1, y, 1 open }\n"
          "cylinder { 0, 2*y, 0.5 open }\n"
          "box { 0, 1 rotate z*90 }\n");
  REQUIRE(r->scene);
  const auto& o = r->scene->objects;
  REQUIRE(o.size() == 7);
  check_vec(ir::world_bounds(o[0]).lo, 0, 1, 2);
  check_vec(ir::world_bounds(o[0]).hi, 2, 3, 4);
  CHECK(o[0].transform->identity);
  check_vec(ir::world_bounds(o[1]).lo, -1, -2, -2);
  check_vec(ir::world_bounds(o[1]).hi, 3, 2, 2);
  const auto& b = std::get<ir::Box>(o[2].shape);
  check_vec(b.lo, -1, 0, 1);
  check_vec(b.hi, 1, 1, 2);
  CHECK_FALSE(o[3].finite);
  const auto& p = std::get<ir::Plane>(o[3].shape);
  check_vec(p.normal, 0, 1, 0);
  CHECK(p.distance == 3);
  // Equal radii make a cone a cylinder.
  const auto* c = std::get_if<ir::Cylinder>(&o[4].shape);
  REQUIRE(c);
  CHECK(c->open);
  CHECK(c->radius == 1);
  CHECK(std::get<ir::Cylinder>(o[5].shape).open);
  check_vec(ir::world_bounds(o[5]).lo, -0.5, 0, -0.5);
  check_vec(ir::world_bounds(o[5]).hi, 0.5, 2, 0.5);
  // The unit box turned about z: x in [-1, 0], y in [0, 1].
  check_vec(ir::world_bounds(o[6]).lo, -1, 0, 0);
  check_vec(ir::world_bounds(o[6]).hi, 0, 1, 1);
  CHECK(r->file->locate(o[6].origin.begin).line == 7);
}

TEST_CASE("lower scene: shape checks are errors, all reported") {
  auto r =
      run("sphere { 0, 0 }\n"
          "sphere { 0, -1 }\n"
          "cylinder { 0, 0, 1 }\n"
          "plane { 0, 1 }\n"
          "cone { 0, -1, y, 1 }\n"
          "box { 0, 0 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:13: error: the radius of a sphere must be positive, not 0\n"
        "2:13: error: the radius of a sphere must be positive, not -1\n"
        "3:1: error: the base and the cap of this cylinder are the same point\n"
        "4:9: error: the normal of a plane must not be zero\n"
        "5:11: error: the radius of a cone must not be negative, not -1\n");
}

TEST_CASE("lower scene: a degenerate triangle is dropped with a warning") {
  auto r = run("triangle { 0, x, 2*x }\ntriangle { 0, x, y }\n");
  REQUIRE(r->scene);
  CHECK(r->scene->objects.size() == 1);
  CHECK(r->warnings() == 1);
}

TEST_CASE("lower scene: settings defaults by compat, scene values, command-line overrides") {
  {
    auto r = run("sphere { 0, 1 }\n");
    REQUIRE(r->scene);
    const ir::Settings& s = r->scene->settings;
    CHECK(s.compat == ir::Compat::Assignment);
    check_vec(s.ambient_light, 0, 0, 0);
    check_vec(s.background, 0, 0, 0);
    CHECK(s.max_depth == 5);
    CHECK(s.min_weight == doctest::Approx(1.0 / 255));
  }
  {
    lower::CompileOptions o;
    o.compat = ir::Compat::Povray37;
    auto r = run("sphere { 0, 1 }\n", o);
    REQUIRE(r->scene);
    check_vec(r->scene->settings.ambient_light, 1, 1, 1);
    CHECK(r->scene->settings.compat == ir::Compat::Povray37);
  }
  const std::string scene =
      "global_settings { ambient_light rgb <0.5,0.25,1> max_trace_level 8 adc_bailout 0.01 }\n"
      "background { color rgb <0.1,0.2,0.3> }\n";
  {
    auto r = run(scene);
    REQUIRE(r->scene);
    const ir::Settings& s = r->scene->settings;
    check_vec(s.ambient_light, 0.5, 0.25, 1);
    check_vec(s.background, 0.1, 0.2, 0.3);
    CHECK(s.max_depth == 8);
    CHECK(s.min_weight == 0.01);
  }
  {
    lower::CompileOptions o;
    o.max_depth = 2;
    o.min_weight = 0.5;
    auto r = run(scene, o);
    REQUIRE(r->scene);
    CHECK(r->scene->settings.max_depth == 2);
    CHECK(r->scene->settings.min_weight == 0.5);
  }
}

TEST_CASE("lower scene: assumed_gamma is the output's exponent under POV-Ray's rules, a warning under the "
          "assignment's; #version is accepted") {
  auto r = run("#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n");
  REQUIRE(r->scene);
  CHECK(r->warnings() == 1);
  CHECK(r->scene->settings.output_gamma == 1);
  auto q = run("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n");
  REQUIRE(q->scene);
  CHECK(q->warnings() == 0);
  lower::CompileOptions pov;
  pov.compat = ir::Compat::Povray37;
  auto p = run("#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n", pov);
  REQUIRE(p->scene);
  CHECK(p->warnings() == 0);
  CHECK(p->scene->settings.output_gamma == 2.2);
  CHECK(run("global_settings { assumed_gamma -1 }\n")->errors() == 1);
}

TEST_CASE("lower scene: light sources") {
  auto r =
      run("light_source { <1,2,3> }\n"
          "light_source { <0,0,0> color rgb <0.5,0.5,0.5> translate <0,10,0> }\n"
          "light_source { x color red 1 rotate z*90 }\n");
  REQUIRE(r->scene);
  const auto& l = r->scene->lights;
  REQUIRE(l.size() == 3);
  check_vec(l[0].position, 1, 2, 3);
  check_vec(l[0].color, 1, 1, 1);  // white by default
  check_vec(l[1].position, 0, 10, 0);
  check_vec(l[1].color, 0.5, 0.5, 0.5);
  check_vec(l[2].position, 0, 1, 0);
  check_vec(l[2].color, 1, 0, 0);
}

TEST_CASE("lower scene: spot, cylinder, parallel and area lights, with their transforms") {
  auto r = run(
      "light_source { <0,5,0> color rgb 1 spotlight point_at <0,0,0> radius 20 tightness 3 translate x }\n"
      "light_source { <0,5,0> color rgb 1 cylinder point_at <0,0,0> falloff 2 }\n"
      "light_source { <0,5,0> color rgb 1 parallel point_at <0,0,4> shadowless fade_distance 3 fade_power 2 "
      "}\n"
      "light_source { <0,5,0> color rgb 1 area_light 2*x, 3*z, 4, 2 adaptive 1 circular orient rotate 90*y "
      "}\n"
      "light_source { <0,5,0> color rgb 1 spotlight media_interaction off media_attenuation }\n");
  REQUIRE(r->scene);
  CHECK(r->listing() == "");
  const auto& l = r->scene->lights;
  REQUIRE(l.size() == 5);
  CHECK(l[0].kind == ir::LightKind::Spot);
  check_vec(l[0].position, 1, 5, 0);
  check_vec(l[0].point_at, 1, 0, 0);
  check_vec(l[0].direction, 0, -1, 0);
  CHECK(l[0].radius == doctest::Approx(std::cos(20 * 3.14159265358979 / 180)));
  CHECK(l[0].falloff == doctest::Approx(std::cos(45 * 3.14159265358979 / 180)));  // the default
  CHECK(l[0].tightness == 3);
  CHECK(l[1].kind == ir::LightKind::Cylinder);
  CHECK(l[1].parallel);
  CHECK(l[1].radius == 0.75);
  CHECK(l[1].falloff == 2);
  CHECK(l[2].parallel);
  CHECK(l[2].shadowless);
  check_vec(l[2].direction, 0, -5 / std::sqrt(41.0), 4 / std::sqrt(41.0));
  CHECK(l[2].fade_distance == 3);
  CHECK(l[2].fade_power == 2);
  CHECK(l[3].area);
  check_vec(l[3].axis1, 0, 0, -2);  // x turned 90 degrees about y
  check_vec(l[3].axis2, 3, 0, 0);
  CHECK(l[3].size1 == 4);
  CHECK(l[3].size2 == 2);
  CHECK(l[3].adaptive == 1);
  CHECK(l[3].circular);
  CHECK(l[3].orient);
  CHECK(l[4].media_interaction == false);
  CHECK(l[4].media_attenuation == true);
}

TEST_CASE("lower scene: light modifiers in the wrong place are errors") {
  auto r = run("light_source { <0,5,0> color rgb 1 radius 20 }\n");
  CHECK(r->listing() == "1:36: error: 'radius' is only for a spotlight or a cylinder light\n");
  r = run("light_source { <0,5,0> color rgb 1 point_at 0 }\n");
  CHECK(r->listing() == "1:36: error: 'point_at' is only for a spotlight, a cylinder or a parallel light\n");
  r = run("light_source { <0,5,0> color rgb 1 area_light x, z, 0, 3 }\n");
  CHECK(r->listing() == "1:53: error: an area_light has from 1 to 1024 lights along each axis, not 0\n");
  r = run("light_source { <0,5,0> color rgb 1 area_light x, z, 1, 3 circular }\n");
  CHECK(r->listing() == "1:1: error: a circular area_light needs more than 1 light along each axis\n");
  r = run(
      "light_source { <0,5,0> color rgb 1 area_light x, z, 2, 3 jitter }\nlight_source { 0 rgb 1 jitter }\n");
  REQUIRE(r->scene);
  CHECK(r->warnings() == 1);  // once per run
}

TEST_CASE("lower scene: a light without a colour is black under povray37, as POV-Ray 3.7.0.10 renders it") {
  lower::CompileOptions o;
  o.compat = ir::Compat::Povray37;
  auto r = run("light_source { <1,2,3> }\nlight_source { <1,2,3> color rgb 0.3 }\n", o);
  REQUIRE(r->scene);
  REQUIRE(r->scene->lights.size() == 2);
  check_vec(r->scene->lights[0].color, 0, 0, 0);
  check_vec(r->scene->lights[1].color, 0.3, 0.3, 0.3);
  CHECK(r->warnings() == 1);
}

TEST_CASE("lower scene: cameras, the last one winning with a warning") {
  auto r =
      run("camera { location <0,0,-10> }\n"
          "camera { look_at <0,0,0> location <5,0,0> angle 90 }\n");
  REQUIRE(r->scene);
  CHECK(r->warnings() == 1);
  const ir::Camera& c = r->scene->camera;
  check_vec(c.location, 5, 0, 0);
  check_vec(c.direction, -0.665, 0, 0);
  check_vec(c.right, 0, 0, 1.33);
  check_vec(c.up, 0, 1, 0);
  auto q = run("camera { location 0 look_at 0 }\n");
  CHECK_FALSE(q->scene);
  CHECK(q->errors() == 1);
}

TEST_CASE("lower scene: declared values of every kind") {
  auto r =
      run("#declare V = <1,2,3>;\n"
          "#declare C = rgb <0.2,0.4,0.6>;\n"
          "#declare P = pigment { C }\n"
          "#declare T = texture { pigment { P } finish { phong 0.5 } }\n"
          "#declare I = interior { ior 1.2 }\n"
          "#declare T2 = T;\n"
          "sphere { V, 1 texture { T2 } interior { I } }\n");
  REQUIRE(r->scene);
  const auto& s = *r->scene;
  REQUIRE(s.objects.size() == 1);
  check_vec(std::get<ir::Sphere>(s.objects[0].shape).center, 1, 2, 3);
  const ir::Material m = material_of(s, 0);
  check_vec(m.color, 0.2, 0.4, 0.6);
  CHECK(m.phong == 0.5);
  CHECK(m.ior == 1.2);
}

TEST_CASE("lower scene: a failed declaration is reported once, not at each use") {
  auto r =
      run("#declare R = sqrt(-1);\n"
          "sphere { 0, R }\n"
          "sphere { 0, R * 2 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->errors() == 1);
}

TEST_CASE("lower scene: a scene made of errors stops after about a thousand") {
  std::string text;
  for (int i = 0; i < 3000; ++i) text += "sphere { 0, Undeclared" + std::to_string(i) + " }\n";
  auto r = run(text);
  CHECK_FALSE(r->scene);
  CHECK(r->errors() > 1000);
  CHECK(r->errors() < 1100);
  CHECK(r->diags.all().back().message.starts_with("too many errors"));
}
