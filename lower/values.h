// The typed values lower/ works with: what an expression evaluates to (a float, a vector or a
// colour), and what a declaration can hold (also a pigment, finish, texture, interior or object).
// Everything here is resolved: no AST pointers, no names.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <initializer_list>
#include <memory>
#include <optional>
#include <variant>

#include "ast/source.h"
#include "trace/ir.h"

namespace povc::lower {

using Vec3 = glm::dvec3;
using Mat4 = glm::dmat4;  // column-major, as GLM: m[col][row]

// A colour's five channels: red, green, blue, filter, transmit.
struct Colour {
  double r = 0, g = 0, b = 0, f = 0, t = 0;

  Vec3 rgb() const { return {r, g, b}; }
  bool operator==(const Colour&) const = default;
};

// ---- expression values ---------------------------------------------------------------------

// What an expression evaluates to, POV-Ray style: up to five numbers. A float has one, a vector
// two to five (`<1,2>`, `<1,2,3>`, `<1,2,3,4>`), a colour always five (r g b f t). Components at
// and past `size` are zero.
enum class NumKind { Float, Vector, Colour };

struct Value {
  NumKind kind = NumKind::Float;
  int size = 1;
  std::array<double, 5> c{};

  static Value of_float(double v) {
    Value out;
    out.c[0] = v;
    return out;
  }
  static Value of_vector(std::initializer_list<double> comps) {
    Value out;
    out.kind = NumKind::Vector;
    out.size = 0;
    for (double v : comps) out.c[static_cast<size_t>(out.size++)] = v;
    return out;
  }
  static Value of_colour(const Colour& col) {
    Value out;
    out.kind = NumKind::Colour;
    out.size = 5;
    out.c = {col.r, col.g, col.b, col.f, col.t};
    return out;
  }
  Colour channels() const { return {c[0], c[1], c[2], c[3], c[4]}; }
};

// ---- surfaces ------------------------------------------------------------------------------

// A pigment: povc has plain colours only.
struct PigmentValue {
  Colour colour;  // default black, f = t = 0
  bool operator==(const PigmentValue&) const = default;
};

// A finish with every item at its value; `finish {}` is exactly this default (SEMANTICS.md).
struct FinishValue {
  Vec3 ambient{0.1};
  double diffuse = 0.6;
  double brilliance = 1;
  double phong = 0;
  double phong_size = 40;
  double specular = 0;
  double roughness = 0.05;
  double metallic = 0;
  Vec3 reflection{0.0};
  // The POV-Ray 3.1 forms inside a finish. `ior` replaces the object's interior ior when the
  // object is finished (as POV-Ray 3.7 does); `refraction` scales the transmitted light.
  std::optional<double> ior;
  double refraction = 1;

  bool operator==(const FinishValue&) const = default;
};

struct TextureValue {
  PigmentValue pigment;
  FinishValue finish;
  bool operator==(const TextureValue&) const = default;
};

struct InteriorValue {
  std::optional<double> ior;  // unset: 1 (or a finish's 3.1 ior)
  bool operator==(const InteriorValue&) const = default;
};

// ---- transforms and objects ----------------------------------------------------------------

// An affine map and its inverse, kept together so that the inverse is built exactly from the
// inverses of the parts rather than by inverting the product.
struct Xform {
  Mat4 to_world{1.0};
  Mat4 to_local{1.0};
};

// An object as declared or written: its shape in object space, its transform and its surface.
struct ObjectValue {
  ir::Shape shape;
  Xform transform;
  TextureValue texture;
  bool has_texture = false;  // a texture{} was applied (a later one replaces it)
  InteriorValue interior;
  bool no_shadow = false;
  SourceRange origin;  // where the object was written (for `object { NAME }`, that use)
};

// ---- symbols -------------------------------------------------------------------------------

// What a declared name holds. `Invalid` marks a name whose declaration failed: uses of it are
// not reported again.
enum class Kind { Float, Vector, Colour, Pigment, Finish, Texture, Interior, Object, Invalid };

// "a float", "an interior", ...
const char* kind_phrase(Kind k);

inline Kind kind_of(const Value& v) {
  switch (v.kind) {
    case NumKind::Float: return Kind::Float;
    case NumKind::Vector: return Kind::Vector;
    case NumKind::Colour: return Kind::Colour;
  }
  return Kind::Float;
}

struct Symbol {
  Kind kind = Kind::Invalid;
  SourceRange declared;  // the name in its (latest) declaration
  std::variant<std::monostate, Value, PigmentValue, FinishValue, TextureValue, InteriorValue,
               std::shared_ptr<const ObjectValue>>
      value;
};

}  // namespace povc::lower
