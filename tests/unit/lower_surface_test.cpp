// lower/: pigments, finishes, textures and interiors read from scene text: the defaults, a second
// block modifying the first, declared surfaces copied and then modified, the POV-Ray 3.1 finish
// ior, and the material an object ends with. Expected values are hand computations from the
// defaults table (docs/SEMANTICS.md, Defaults) unless a comment says POV-Ray 3.7 printed them
// (#debug of a pigment function, `function { pigment { P } }`, run as `povray +Iscene.pov -D`).
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

// `sphere { 0, 1 SURFACE }` after `before`: one object per line of `surfaces`.
std::unique_ptr<Run> surfaced(const std::string& surfaces, const std::string& before = "") {
  std::string text = before;
  size_t start = 0;
  while (start < surfaces.size()) {
    size_t end = surfaces.find('\n', start);
    if (end == std::string::npos) end = surfaces.size();
    text += "sphere { 0, 1 " + surfaces.substr(start, end - start) + " }\n";
    start = end + 1;
  }
  return run(text);
}

void check_pigment(const ir::Material& m, double red, double green, double blue, double filter,
                   double transmit) {
  check_vec(m.color, red, green, blue);
  CHECK(m.filter == doctest::Approx(filter));
  CHECK(m.transmit == doctest::Approx(transmit));
}

}  // namespace

TEST_CASE("lower surface: finish {} and no surface at all both give the default material") {
  auto r = run("sphere { 0, 1 finish { } }\nsphere { 0, 1 }\n");
  REQUIRE(r->scene);
  const ir::Scene& s = *r->scene;
  REQUIRE(s.objects.size() == 2);
  // Equal finishes are shared: `finish {}` changes nothing.
  CHECK(s.objects[0].finish == s.objects[1].finish);
  for (uint32_t k = 0; k < 2; ++k) {
    CAPTURE(k);
    const ir::Material m = material_of(s, k);
    check_pigment(m, 0, 0, 0, 0, 0);  // the default pigment is black
    check_vec(m.ambient, 0.1, 0.1, 0.1);
    CHECK(m.diffuse == 0.6);
    CHECK(m.brilliance == 1);
    CHECK(m.phong == 0);
    CHECK(m.phong_size == 40);
    CHECK(m.specular == 0);
    CHECK(m.roughness == 0.05);
    CHECK(m.metallic == 0);
    check_vec(m.reflection, 0, 0, 0);
    CHECK(m.ior == 1);
  }
  CHECK(r->listing() == "");
}

TEST_CASE("lower surface: a second finish modifies the first; unwritten items keep their values") {
  auto r = surfaced("finish { phong 1 phong_size 80 } finish { ambient 0.2 phong_size 20 }");
  REQUIRE(r->scene);
  const ir::Material m = material_of(*r->scene, 0);
  CHECK(m.phong == 1);
  CHECK(m.phong_size == 20);
  check_vec(m.ambient, 0.2, 0.2, 0.2);
  CHECK(m.diffuse == 0.6);
}

TEST_CASE("lower surface: finish { NAME items } copies the declaration, then overrides it") {
  // The object's specular 0.7 so far is replaced by the copy of F_Shiny, whose specular is 0.
  auto r = surfaced(
      "finish { specular 0.7 } finish { F_Shiny phong 0.4 }\n"
      "finish { F_Shiny }",
      "#declare F_Shiny = finish { phong 0.9 diffuse 0.3 }\n");
  REQUIRE(r->scene);
  const ir::Material m = material_of(*r->scene, 0);
  CHECK(m.phong == 0.4);
  CHECK(m.diffuse == 0.3);
  CHECK(m.specular == 0);
  // The declaration itself is unchanged by the first use.
  const ir::Material d = material_of(*r->scene, 1);
  CHECK(d.phong == 0.9);
  CHECK(d.diffuse == 0.3);
  CHECK(r->listing() == "");
}

TEST_CASE("lower surface: metallic, ambient and reflection forms") {
  auto r = surfaced(
      "finish { metallic ambient rgb <0.1, 0.2, 0.3> reflection 0.25 }\n"
      "finish { metallic 0.5 reflection rgb <1, 0, 0> }");
  REQUIRE(r->scene);
  const ir::Material a = material_of(*r->scene, 0);
  CHECK(a.metallic == 1);  // a bare metallic is metallic 1
  check_vec(a.ambient, 0.1, 0.2, 0.3);
  check_vec(a.reflection, 0.25, 0.25, 0.25);  // a float is a grey
  const ir::Material b = material_of(*r->scene, 1);
  CHECK(b.metallic == 0.5);
  check_vec(b.reflection, 1, 0, 0);
  CHECK(r->listing() == "");
}

TEST_CASE("lower surface: ior in a finish sets the interior ior (POV-Ray 3.1 form), with a warning") {
  // POV-Ray 3.7 promotes a finish's ior to the object's interior, over the interior's own,
  // whichever is written first.
  auto r = surfaced(
      "finish { ior 1.5 }\n"
      "finish { ior 1.5 } interior { ior 1.33 }\n"
      "interior { ior 1.33 } finish { ior 1.5 }\n"
      "interior { ior 1.33 }");
  REQUIRE(r->scene);
  for (uint32_t k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(material_of(*r->scene, k).ior == 1.5);
  }
  CHECK(material_of(*r->scene, 3).ior == 1.33);
  CHECK(r->listing() ==
        "1:24: warning: 'ior' in a finish is POV-Ray 3.1 syntax; it sets the object's interior ior\n"
        "2:24: warning: 'ior' in a finish is POV-Ray 3.1 syntax; it sets the object's interior ior\n"
        "3:46: warning: 'ior' in a finish is POV-Ray 3.1 syntax; it sets the object's interior ior\n");
}

TEST_CASE("lower surface: ior must be positive, in an interior and in a finish") {
  auto r = surfaced(
      "interior { ior 0 }\n"
      "finish { ior -1.5 }");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:30: error: the ior must be positive, not 0\n"
        "2:28: error: the ior must be positive, not -1.5\n");
}

TEST_CASE("lower surface: interior { NAME } and interior { NAME ior F }") {
  auto r = surfaced(
      "interior { I_Glass }\n"
      "interior { I_Glass ior 1.6 }\n"
      "interior { I_Glass }",
      "#declare I_Glass = interior { ior 1.5 }\n");
  REQUIRE(r->scene);
  CHECK(material_of(*r->scene, 0).ior == 1.5);
  CHECK(material_of(*r->scene, 1).ior == 1.6);
  CHECK(material_of(*r->scene, 2).ior == 1.5);  // the declaration is unchanged
  CHECK(r->listing() == "");
}

TEST_CASE("lower surface: pigment colours, declared pigments and colour names") {
  // POV-Ray printed 1,0,0,0,0; 0,1,0,0,0; 1,1,1,0.5,0 and 0,1,0,0,0 for these pigments.
  auto r = surfaced(
      "pigment { P_Red }\n"
      "pigment { Green }\n"
      "pigment { color rgbf <1, 1, 1, 0.5> }\n"
      "pigment { P_Red color Green }",
      "#declare P_Red = pigment { rgb <1, 0, 0> }\n#declare Green = rgb <0, 1, 0>;\n");
  REQUIRE(r->scene);
  check_pigment(material_of(*r->scene, 0), 1, 0, 0, 0, 0);
  check_pigment(material_of(*r->scene, 1), 0, 1, 0, 0, 0);
  check_pigment(material_of(*r->scene, 2), 1, 1, 1, 0.5, 0);
  // The colour after a declared pigment replaces the declared one's.
  check_pigment(material_of(*r->scene, 3), 0, 1, 0, 0, 0);
  CHECK(r->listing() == "");
}

TEST_CASE("lower surface: a pigment's name of the wrong kind; after 'color' a pigment is not a colour") {
  auto r = surfaced(
      "pigment { F1 }\n"
      "pigment { color P_Red }",
      "#declare F1 = finish { }\n#declare P_Red = pigment { rgb <1, 0, 0> }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "3:25: error: expected a colour or a pigment but 'F1' is a finish\n"
        "4:31: error: expected a colour but 'P_Red' is a pigment\n");
  const auto& all = r->diags.all();
  REQUIRE(all.size() == 2);
  // Each names where the name was declared.
  REQUIRE(all[0].notes.size() == 1);
  CHECK(all[0].notes[0].message == "'F1' is declared here");
  CHECK(r->line_of(all[0].notes[0].range) == 1);
  REQUIRE(all[1].notes.size() == 1);
  CHECK(r->line_of(all[1].notes[0].range) == 2);
}

TEST_CASE(
    "lower surface: texture { NAME items } starts from the declaration, texture { items } from the default") {
  auto r = surfaced(
      "texture { T_Blue finish { ambient 0.3 } }\n"
      "texture { pigment { rgb <1, 1, 0> } }\n"
      "texture { T_Blue }",
      "#declare T_Blue = texture { pigment { rgb <0, 0, 1> } finish { phong 1 } }\n");
  REQUIRE(r->scene);
  const ir::Material a = material_of(*r->scene, 0);
  check_pigment(a, 0, 0, 1, 0, 0);
  CHECK(a.phong == 1);
  check_vec(a.ambient, 0.3, 0.3, 0.3);
  const ir::Material b = material_of(*r->scene, 1);
  check_pigment(b, 1, 1, 0, 0, 0);
  CHECK(b.phong == 0);
  check_vec(b.ambient, 0.1, 0.1, 0.1);
  // The declaration is unchanged by the first use.
  const ir::Material c = material_of(*r->scene, 2);
  check_pigment(c, 0, 0, 1, 0, 0);
  CHECK(c.phong == 1);
  check_vec(c.ambient, 0.1, 0.1, 0.1);
  CHECK(r->listing() == "");
}

TEST_CASE("lower surface: a reused name of the wrong kind, or undeclared") {
  auto r = surfaced(
      "finish { P_Red }\n"
      "texture { T_Nope }",
      "#declare P_Red = pigment { rgb <1, 0, 0> }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "2:24: error: expected a finish but 'P_Red' is a pigment\n"
        "3:25: error: undeclared identifier 'T_Nope'\n");
}

TEST_CASE("lower surface: the material carries every channel and finish item") {
  auto r = surfaced(
      "pigment { rgbft <0.1, 0.2, 0.3, 0.4, 0.5> }"
      " finish { ambient rgb <0.01, 0.02, 0.03> diffuse 0.7 brilliance 2 phong 0.8 phong_size 25"
      " specular 0.3 roughness 0.01 metallic reflection rgb <0.5, 0.6, 0.7> }"
      " interior { ior 2.4 }");
  REQUIRE(r->scene);
  const ir::Material m = material_of(*r->scene, 0);
  check_pigment(m, 0.1, 0.2, 0.3, 0.4, 0.5);
  check_vec(m.ambient, 0.01, 0.02, 0.03);
  CHECK(m.diffuse == 0.7);
  CHECK(m.brilliance == 2);
  CHECK(m.phong == 0.8);
  CHECK(m.phong_size == 25);
  CHECK(m.specular == 0.3);
  CHECK(m.roughness == 0.01);
  CHECK(m.metallic == 1);
  check_vec(m.reflection, 0.5, 0.6, 0.7);
  CHECK(m.ior == 2.4);
  CHECK(r->listing() == "");
}
