// grammar/keywords: reserved words and the nearest-keyword suggestion behind "did you mean".
#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <string_view>

#include "grammar/keywords.h"

using namespace povc::grammar;

namespace {

// Candidate lists as the readers give them (the keywords of a block).
using sv = std::string_view;
namespace lists {
constexpr sv kObjectModifier[] = {"pigment", "finish", "texture", "interior", "translate",
                                  "rotate",  "scale",  "matrix",  "no_shadow"};
constexpr sv kStatement[] = {
    "sphere",          "box",    "cylinder", "cone",         "plane",           "quadric",   "triangle",
    "smooth_triangle", "object", "camera",   "light_source", "global_settings", "background"};
constexpr sv kFinish[] = {"ambient",   "diffuse",  "brilliance", "phong",      "phong_size", "specular",
                          "roughness", "metallic", "reflection", "refraction", "ior"};
constexpr sv kCamera[] = {"location", "look_at",     "up",        "right",  "direction", "sky",
                          "angle",    "perspective", "translate", "rotate", "scale",     "matrix"};
constexpr sv kInterior[] = {"ior"};
constexpr sv kLight[] = {"color", "colour", "rgb",       "rgbf",   "rgbt",  "rgbft", "red",
                         "green", "blue",   "translate", "rotate", "scale", "matrix"};
constexpr sv kGlobal[] = {"ambient_light", "max_trace_level", "adc_bailout", "assumed_gamma"};
constexpr sv kColor[] = {"color", "colour", "rgb",  "rgbf",   "rgbt",    "rgbft",
                         "red",   "green",  "blue", "filter", "transmit"};
}  // namespace lists
namespace kl = lists;

// The suggestion as a plain string ("" for none), so that failures print readably.
std::string suggest(std::string_view word, std::span<const std::string_view> candidates) {
  const std::optional<std::string_view> k = nearest_keyword(word, candidates);
  return k ? std::string(*k) : std::string();
}

}  // namespace

TEST_CASE("nearest_keyword: one edit away is suggested") {
  CHECK(suggest("finsh", kl::kObjectModifier) == "finish");  // a letter left out
  CHECK(suggest("sphrere", kl::kStatement) == "sphere");     // a letter added
  CHECK(suggest("phong_siz", kl::kFinish) == "phong_size");  // a letter left out at the end
  CHECK(suggest("locaton", kl::kCamera) == "location");      // a letter left out
  CHECK(suggest("ir", kl::kInterior) == "ior");              // short words allow one edit
  CHECK(suggest("declar", all_directives()) == "declare");
  CHECK(suggest("colr", kl::kLight) == "color");
}

TEST_CASE("nearest_keyword: case is ignored so a capitalised keyword gets its lower-case form") {
  CHECK(suggest("Sphere", kl::kStatement) == "sphere");
  CHECK(suggest("PIGMENT", kl::kObjectModifier) == "pigment");
  CHECK(suggest("sphere", kl::kStatement) == "sphere");
}

TEST_CASE("nearest_keyword: too far away is no suggestion") {
  CHECK(suggest("xyz", kl::kStatement).empty());
  CHECK(suggest("shiny", kl::kObjectModifier).empty());
  CHECK(suggest("frobnicate", all_directives()).empty());
  CHECK(suggest("", kl::kInterior).empty());
  CHECK(suggest("ma", kl::kGlobal).empty());  // two letters: too short to be an abbreviation
  CHECK(suggest(std::string(65, 'a'), kl::kStatement).empty());
}

TEST_CASE("nearest_keyword: the threshold is a third of the word's length") {
  // Two edits in a six-letter word are allowed (6 / 3 = 2), three are not.
  CHECK(suggest("sphexx", kl::kStatement) == "sphere");
  CHECK(suggest("sphxxx", kl::kStatement).empty());
}

TEST_CASE("nearest_keyword: an abbreviation suggests the shortest keyword it starts") {
  CHECK(suggest("max_trace", kl::kGlobal) == "max_trace_level");
  CHECK(suggest("pig", kl::kObjectModifier) == "pigment");
  CHECK(suggest("col", kl::kColor) == "color");  // not "colour"
}

TEST_CASE("nearest_keyword: among keywords equally near the first listed wins") {
  // rgb, rgbf and rgbt are each one edit from "rgbx"; rgb comes first in kColor.
  CHECK(suggest("rgbx", kl::kColor) == "rgb");
}

TEST_CASE("find_keyword: POV-Ray 3.7's reserved words as whole words, each with its id") {
  for (sv w : {"sphere", "smooth_triangle", "phong_size", "rgbft", "open", "sqrt", "pi", "x", "union",
               "ifndef", "steps", "vturbulence"}) {
    REQUIRE(find_keyword(w));
    CHECK(keyword_text(*find_keyword(w)) == w);
  }
  CHECK(*find_keyword("sphere") == povc::grammar::kw("sphere"));
  // Words POV-Ray 3.7.0.10 lets a scene declare are not reserved, whatever its manual lists.
  for (sv w : {"spheres", "sphere_radius", "Sphere", "rgb2", "xy", "", "albedo", "image_width", "clock_delta",
               "input_file_name", "a"}) {
    CHECK_FALSE(find_keyword(w));
  }
}

TEST_CASE("find_directive: the words after '#'") {
  CHECK(find_directive("declare") == dir("declare"));
  CHECK(find_directive("write") == dir("write"));
  CHECK(directive_text(dir("ifndef")) == "ifndef");
  CHECK_FALSE(find_directive("include_once"));
  CHECK_FALSE(find_directive("Declare"));
}
