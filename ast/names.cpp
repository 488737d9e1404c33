#include "ast/expr.h"
#include "ast/scene.h"

namespace povc::ast {

const char* to_string(ColorForm f) {
  switch (f) {
    case ColorForm::Rgb: return "rgb";
    case ColorForm::Rgbf: return "rgbf";
    case ColorForm::Rgbt: return "rgbt";
    case ColorForm::Rgbft: return "rgbft";
  }
  return "rgb";
}

const char* to_string(Channel c) {
  switch (c) {
    case Channel::Red: return "red";
    case Channel::Green: return "green";
    case Channel::Blue: return "blue";
    case Channel::Filter: return "filter";
    case Channel::Transmit: return "transmit";
  }
  return "red";
}

const char* shape_keyword(const Shape& s) {
  static constexpr const char* names[] = {"sphere",  "box",      "cylinder",        "cone",   "plane",
                                          "quadric", "triangle", "smooth_triangle", "object", "object"};
  return names[s.index()];
}

}  // namespace povc::ast
