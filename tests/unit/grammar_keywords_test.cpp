// grammar/keywords: reserved words and the nearest-keyword suggestion behind "did you mean".
#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <string_view>

#include "grammar/keywords.h"

using namespace povc::grammar;
namespace kw = povc::grammar::keywords;

namespace {

// The suggestion as a plain string ("" for none), so that failures print readably.
std::string suggest(std::string_view word, std::span<const std::string_view> candidates) {
  const std::optional<std::string_view> k = nearest_keyword(word, candidates);
  return k ? std::string(*k) : std::string();
}

}  // namespace

TEST_CASE("nearest_keyword: one edit away is suggested") {
  CHECK(suggest("finsh", kw::kObjectModifier) == "finish");  // a letter left out
  CHECK(suggest("sphrere", kw::kStatement) == "sphere");     // a letter added
  CHECK(suggest("phong_siz", kw::kFinish) == "phong_size");  // a letter left out at the end
  CHECK(suggest("locaton", kw::kCamera) == "location");      // a letter left out
  CHECK(suggest("ir", kw::kInterior) == "ior");              // short words allow one edit
  CHECK(suggest("declar", kw::kDirective) == "declare");
  CHECK(suggest("colr", kw::kLight) == "color");
}

TEST_CASE("nearest_keyword: case is ignored so a capitalised keyword gets its lower-case form") {
  CHECK(suggest("Sphere", kw::kStatement) == "sphere");
  CHECK(suggest("PIGMENT", kw::kObjectModifier) == "pigment");
  CHECK(suggest("sphere", kw::kStatement) == "sphere");
}

TEST_CASE("nearest_keyword: too far away is no suggestion") {
  CHECK(suggest("xyz", kw::kStatement).empty());
  CHECK(suggest("shiny", kw::kObjectModifier).empty());
  CHECK(suggest("frobnicate", kw::kDirective).empty());
  CHECK(suggest("", kw::kInterior).empty());
  CHECK(suggest("ma", kw::kGlobal).empty());  // two letters: too short to be an abbreviation
  CHECK(suggest(std::string(65, 'a'), kw::kStatement).empty());
}

TEST_CASE("nearest_keyword: the threshold is a third of the word's length") {
  // Two edits in a six-letter word are allowed (6 / 3 = 2), three are not.
  CHECK(suggest("sphexx", kw::kStatement) == "sphere");
  CHECK(suggest("sphxxx", kw::kStatement).empty());
}

TEST_CASE("nearest_keyword: an abbreviation suggests the shortest keyword it starts") {
  CHECK(suggest("max_trace", kw::kGlobal) == "max_trace_level");
  CHECK(suggest("pig", kw::kObjectModifier) == "pigment");
  CHECK(suggest("col", kw::kColor) == "color");  // not "colour"
}

TEST_CASE("nearest_keyword: among keywords equally near the first listed wins") {
  // rgb, rgbf and rgbt are each one edit from "rgbx"; rgb comes first in kColor.
  CHECK(suggest("rgbx", kw::kColor) == "rgb");
}

TEST_CASE("is_reserved: keywords and functions and constants and later words as whole words") {
  CHECK(is_reserved("sphere"));
  CHECK(is_reserved("smooth_triangle"));
  CHECK(is_reserved("phong_size"));
  CHECK(is_reserved("rgbft"));
  CHECK(is_reserved("open"));
  CHECK(is_reserved("sqrt"));
  CHECK(is_reserved("pi"));
  CHECK(is_reserved("x"));
  CHECK(is_reserved("union"));
  CHECK(is_reserved("include"));
  CHECK_FALSE(is_reserved("spheres"));
  CHECK_FALSE(is_reserved("sphere_radius"));
  CHECK_FALSE(is_reserved("Sphere"));
  CHECK_FALSE(is_reserved("rgb2"));
  CHECK_FALSE(is_reserved("xy"));
  CHECK_FALSE(is_reserved(""));
}
