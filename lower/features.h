// POV-Ray 3.7's items that povc does not have yet, block by block: each reader asks here about a
// keyword it does not read itself, so that a feature of a later issue is named as such
// ("pattern 'marble' is not supported by povc yet") and a misspelled or misplaced keyword is an
// error. Some items change nothing povc draws (`hollow` without media, `photons {}` without
// photon mapping): those are read and passed over.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace povc::lower {

// The block a keyword is met in.
enum class Context {
  Statement,
  Object,
  Pigment,
  Finish,
  Texture,
  Interior,
  Material,
  Camera,
  Light,
  Global,
  Value,
  Normal
};

// What follows an item's keyword, so that a passed-over item can be read past.
enum class ItemArg {
  None,
  OptionalFloat,  // `hollow`, `hollow on`, `sturm 1`
  Float,
  Vector,
  Block,  // `photons { ... }`
  Word,   // `charset utf8`
};

struct Feature {
  std::string_view what;     // for messages: "pattern 'marble'", "'area_light' in a light_source"
  bool passed_over = false;  // read and dropped: it changes nothing in povc's pictures
  ItemArg arg = ItemArg::None;
};

// The feature `keyword` is in `context`, if POV-Ray 3.7 has it there and povc does not.
const Feature* find_feature(Context context, uint16_t keyword);

}  // namespace povc::lower
