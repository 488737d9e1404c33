// Layered and patterned textures: what lower/ makes of `texture { A } texture { B }`, material
// and texture patterns, and what the tracer computes for two layers and a texture pattern's
// blend. The expected values are hand computations from docs/SEMANTICS.md (Layered and
// patterned textures); the pictures are checked against POV-Ray by tests/conformance/tex_*.
#include <doctest/doctest.h>

#include "lower_test_util.h"
#include "tests/unit/trace_test_util.h"
#include "trace/texture.h"
#include "trace/tracer.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

const ir::Texture& texture_of(const ir::Scene& s, uint32_t k) {
  REQUIRE(s.objects[k].texture < s.textures.size());
  return s.textures[s.objects[k].texture];
}

// A layer lit by ambient light only (ambient 1, no diffuse): its colour is P.rgb * (1 - f - t).
ir::TextureLayer ambient_layer(ir::Scene& s, Vec3 rgb, double filter, double transmit) {
  ir::Finish f;
  f.ambient = Vec3(1.0);
  f.diffuse = 0;
  ir::TextureLayer layer;
  layer.pigment.color = rgb;
  layer.pigment.filter = filter;
  layer.pigment.transmit = transmit;
  layer.finish = static_cast<uint32_t>(s.finishes.size());
  s.finishes.push_back(f);
  return layer;
}

Vec3 centre_colour(const ir::Scene& s) {
  const World world(s);
  Tracer tracer(s, world);
  return tracer.camera_ray({{0, 0, 0}, {0, 0, 1}});
}

}  // namespace

TEST_CASE("lower textures: a later texture lies over the earlier one, unless it hides it") {
  auto r = lower::test::run(
      "sphere { 0, 1 texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgbt <0, 0, 1, 0.5> } } }\n"
      "sphere { 0, 1 texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 0, 1> } } }\n"
      "#declare T = texture { pigment { rgb <0, 1, 0> } } texture { pigment { rgbf <1, 1, 1, 1> } }\n"
      "sphere { 0, 1 texture { T } texture { pigment { rgbt <1, 1, 0, 0.2> } } }\n"
      "sphere { 0, 1 texture { T pigment { rgbt <1, 1, 1, 0.7> } } }\n");
  REQUIRE(r->scene);
  INFO(r->listing());
  const ir::Scene& s = *r->scene;
  REQUIRE(s.objects.size() == 4);
  const ir::Texture& two = texture_of(s, 0);
  REQUIRE(two.layers.size() == 2);
  CHECK(two.layers[0].pigment.color == Vec3(0, 0, 1));  // the top layer first
  CHECK(two.layers[0].pigment.transmit == 0.5);
  CHECK(two.layers[1].pigment.color == Vec3(1, 0, 0));
  // An opaque top layer hides the one under it: one layer, no texture of its own.
  CHECK(s.objects[1].texture == ir::kNoTexture);
  CHECK(s.objects[1].pigment.color == Vec3(0, 0, 1));
  // A declared layered texture under another: three layers.
  const ir::Texture& three = texture_of(s, 2);
  REQUIRE(three.layers.size() == 3);
  CHECK(three.layers[0].pigment.color == Vec3(1, 1, 0));
  CHECK(three.layers[1].pigment.filter == 1);
  CHECK(three.layers[2].pigment.color == Vec3(0, 1, 0));
  // `texture { T pigment { ... } }` changes T's top layer only.
  const ir::Texture& changed = texture_of(s, 3);
  REQUIRE(changed.layers.size() == 2);
  CHECK(changed.layers[0].pigment.transmit == 0.7);
  CHECK(changed.layers[1].pigment.color == Vec3(0, 1, 0));
}

TEST_CASE("lower textures: material, texture patterns and what is not built yet") {
  auto r = lower::test::run(
      "#declare M = material { texture { pigment { rgbt <1, 0, 0, 0.5> } } interior { ior 1.5 } }\n"
      "sphere { 0, 1 pigment { rgb 1 } material { M } }\n"
      "sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } } }\n"
      "sphere { 0, 1 texture { gradient x texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb 0 }] } } }\n");
  REQUIRE(r->scene);
  INFO(r->listing());
  const ir::Scene& s = *r->scene;
  REQUIRE(s.objects.size() == 3);
  const ir::Texture& m = texture_of(s, 0);
  REQUIRE(m.layers.size() == 2);  // the material's texture over the object's pigment
  CHECK(m.layers[0].pigment.transmit == 0.5);
  CHECK(m.layers[1].pigment.color == Vec3(1, 1, 1));
  CHECK(s.finishes[s.objects[0].finish].ior == 1.5);
  const ir::Texture& checker = texture_of(s, 1);
  REQUIRE(checker.pattern.size() == 1);
  CHECK(checker.pattern[0].kind == ir::PatternKind::Checker);
  REQUIRE(checker.entries.size() == 2);
  const ir::Texture& map = texture_of(s, 2);
  REQUIRE(map.entries.size() == 2);
  CHECK(map.pattern[0].map[1].value == 1);

  auto mixed = lower::test::run(
      "sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }\n"
      "  texture { pigment { rgbt <1, 1, 1, 0.5> } } }\n");
  // POV-Ray 3.7 cannot layer a texture pattern ("Cannot parse input"), over or under a layer.
  CHECK(mixed->errors() == 1);
  CHECK(mixed->listing().find("a texture pattern cannot be layered with other textures") != std::string::npos);
  auto under = lower::test::run(
      "#declare P = texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }\n"
      "#declare S = sphere { 0, 1 texture { P } }\n"
      "object { S pigment { rgb <1, 0, 0> } }\n"
      "sphere { 0, 1 pigment { rgb 1 } texture { P } }\n");
  CHECK(under->errors() == 2);
  // A loop of layers stops at a thousand.
  auto many = lower::test::run(
      "sphere { 0, 1 #for (I, 1, 1200) texture { pigment { rgbt <1, 1, 1, 0.99> } } #end }\n");
  CHECK(many->errors() >= 1);  // each texture past the bound is reported
  CHECK(many->listing().find("at most 1000 layers") != std::string::npos);
}

TEST_CASE("trace textures: two layers, the lower one seen through the upper one's filter colour") {
  // Top: rgbt <1, 0, 0, 0.5> shows 0.5 of its red and lets through P.rgb * f + t = 0.5 grey;
  // bottom: opaque green, seen through that: (0, 0.5, 0). Nothing is transmitted after it.
  ir::Scene s;
  s.settings.ambient_light = Vec3(1.0);
  ir::Object o = object(ir::Sphere{{0, 0, 3}, 1});
  o.finish = static_cast<uint32_t>(s.finishes.size());
  s.finishes.emplace_back();
  ir::Texture t;
  t.layers.push_back(ambient_layer(s, {1, 0, 0}, 0, 0.5));
  t.layers.push_back(ambient_layer(s, {0, 1, 0}, 0, 0));
  s.textures.push_back(t);
  o.texture = 0;
  s.objects.push_back(o);
  check_vec(centre_colour(s), {0.5, 0.5, 0});
  // Filtering instead: rgbf <1, 0, 0, 0.5> lets through (0.5, 0, 0): the green is not seen.
  s.textures[0].layers[0] = ambient_layer(s, {1, 0, 0}, 0.5, 0);
  check_vec(centre_colour(s), {0.5, 0, 0});
  // The background behind two black transmitting layers: t1 * t2 = 0.25 of it at each of the
  // sphere's two surfaces the ray crosses, 0.0625 in all.
  s.settings.background = Vec3(1.0);
  s.textures[0].layers[0] = ambient_layer(s, {0, 0, 0}, 0, 0.5);
  s.textures[0].layers[1] = ambient_layer(s, {0, 0, 0}, 0, 0.5);
  check_vec(centre_colour(s), {0.0625, 0.0625, 0.0625});
  // And a shadow ray through both is filtered the same (each crossing: 0.25).
  const World world(s);
  check_vec(texture_filter(s, 0, {0, 0, 2}), {0.25, 0.25, 0.25});
  CHECK(texture_may_transmit(s, 0));
}

TEST_CASE("trace textures: a texture pattern's blend weights") {
  ir::Pattern p;
  p.map = {{0.2, {}}, {0.6, {}}};
  TextureBlend b = texture_blend(p, 0.3);  // a quarter of the way from 0.2 to 0.6
  CHECK(b.a == 0);
  CHECK(b.b == 1);
  CHECK(b.wb == doctest::Approx(0.25));
  b = texture_blend(p, 0.1);  // before the first entry: the first alone
  CHECK(b.a == 0);
  CHECK(b.b == 0);
  b = texture_blend(p, 0.6);  // on the last: the last alone
  CHECK(b.a == 1);
  CHECK(b.b == 1);
}
