// The values the interpreter computes: numbers (a float, a vector or a colour), strings, arrays,
// and the scene's pieces (pigment, finish, texture, interior, object, light, camera, transform),
// plus macros and file handles, which live among the declared names as POV-Ray keeps them.
// Everything here is resolved: no token or AST pointers, only numbers and source ranges.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/source.h"
#include "ast/token.h"
#include "trace/ir.h"

namespace povc::lower {

using Vec3 = glm::dvec3;
using Mat4 = glm::dmat4;  // column-major, as GLM: m[col][row]

// The largest magnitude povc traces (lower/ranges.cpp): its square, 1e300, is still a double.
inline constexpr double kLargestTraced = 1e150;

// A colour's five channels: red, green, blue, filter, transmit.
struct Colour {
  double r = 0, g = 0, b = 0, f = 0, t = 0;

  Vec3 rgb() const { return {r, g, b}; }
  bool operator==(const Colour&) const = default;
};

// ---- numbers ---------------------------------------------------------------------------------

// What a numeric expression evaluates to, POV-Ray style: up to five numbers. A float has one, a
// vector two to five (`<1,2>`, `<1,2,3>`, `<1,2,3,4>`), a colour always five (r g b f t).
// Components at and past `size` are zero.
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
  static Value of_vec3(const Vec3& v) { return of_vector({v.x, v.y, v.z}); }
  static Value of_colour(const Colour& col) {
    Value out;
    out.kind = NumKind::Colour;
    out.size = 5;
    out.c = {col.r, col.g, col.b, col.f, col.t};
    return out;
  }
  Colour channels() const { return {c[0], c[1], c[2], c[3], c[4]}; }
};

// ---- surfaces --------------------------------------------------------------------------------

struct PatternValue;

// A pigment: a plain colour, or a pattern of pigments (shared, as declared pigments are copied
// at every use; a change makes a new one).
struct PigmentValue {
  Colour colour;                                // default black, f = t = 0; unused with a pattern
  std::shared_ptr<const PatternValue> pattern;  // null: the plain colour
  bool operator==(const PigmentValue&) const = default;
};

struct PatternMapValue {
  double value = 0;
  PigmentValue pigment;
};

// A patterned pigment as read: the IR's pattern (its map left empty) and its map's entries.
struct PatternValue {
  ir::Pattern params;
  std::vector<PatternMapValue> map;  // colour_map, pigment_map or list; empty: the pattern's default
  bool list = false;                 // the entries are a list (checker, hexagon, brick)
  bool default_map = false;          // the map is the pattern's default, none having been written
};

// Whether any colour the pigment can give has a filter or transmit channel.
bool pigment_may_transmit(const PigmentValue& pigment);

// A pigment moved with what it is on: its pattern's point goes through the inverse first.
void transform_pigment(PigmentValue& pigment, const Mat4& to_local);
// `warp { ... }` added to a pattern's chain, before the transforms written so far.
void add_warp(ir::Pattern& pattern, const ir::Warp& warp);

// A finish with every item at its value, from ir::FinishItems' defaults: `finish {}` is exactly
// the default.
struct FinishValue : ir::FinishItems {
  // The POV-Ray 3.1 forms inside a finish. `ior` replaces the object's interior ior when the
  // object is finished (as POV-Ray 3.7 does); `refraction` scales the transmitted light.
  std::optional<double> ior3_1;
  double refraction = 1;
};

// A declared `color_map { ... }` or `pigment_map { ... }`: its entries, as a pattern takes them.
struct MapValue {
  std::vector<PatternMapValue> entries;
};

// A normal { ... } as read: the IR's normal pattern, its transforms still to be added to as it moves
// with what it is on (shared, as a pigment's pattern: a change makes a new one).
struct NormalValue {
  ir::Normal params = [] {
    ir::Normal n;
    n.pattern.noise_generator = 0;  // the scene's, unless the normal says
    return n;
  }();
  bool has_pattern = false;  // POV-Ray needs one (only #default's normal may lack it)
  struct Entry {
    double value = 0;
    std::shared_ptr<const NormalValue> normal;
  };
  std::vector<Entry> map;  // normal_map, or a list pattern's normals (params.normal_map is left empty)
};

struct TexturePatternValue;

// A texture: its top layer's pigment, finish and normal, or (`pattern` set) a pattern of
// textures; and the layers under it (POV-Ray's texture list). Shared parts, as pigments' patterns.
struct TextureValue {
  PigmentValue pigment;
  FinishValue finish;
  std::shared_ptr<const NormalValue> normal;  // null: the surface's own normal
  // texture_map, or checker/hexagon/brick of textures: pigment, finish and normal are unused.
  std::shared_ptr<const TexturePatternValue> pattern;
  // The layers under this one, the nearest first (`texture { A } texture { B }` is B over A).
  std::shared_ptr<const std::vector<TextureValue>> under;

  bool layered() const { return under && !under->empty(); }
};

// A texture pattern as read: the IR's pattern (its map's pigments unused) and its textures.
struct TexturePatternValue {
  ir::Pattern params;
  struct Entry {
    double value = 0;
    TextureValue texture;
  };
  std::vector<Entry> map;
};

// A texture moved with what it is on: its pigment's and normal's patterns (a texture pattern's
// own pattern only, as POV-Ray moves it), and every layer under it.
void transform_texture(TextureValue& texture, const Mat4& to_local);

// Whether any point of the texture may let light through to what is under it: each of its
// layers may (a texture pattern: one of its textures may).
bool texture_may_transmit(const TextureValue& texture);

// `top` laid over `below` (a later `texture { }` on an object): top's layers, then below's, unless
// top lets nothing through, which hides below (POV-Ray stops at such a layer).
TextureValue layer_over(TextureValue top, const TextureValue& below);

struct InteriorValue {
  std::optional<double> ior;  // unset: 1 (or a finish's 3.1 ior)
};

// material { [NAME] texture { ... } ... interior { ... } transforms }: what it puts on an object.
struct MaterialValue {
  TextureValue texture;
  bool has_texture = false;
  InteriorValue interior;
};

// ---- transforms, objects, lights, cameras ----------------------------------------------------

// An affine map and its inverse, kept together so that the inverse is built exactly from the
// inverses of the parts rather than by inverting the product.
struct Xform {
  Mat4 to_world{1.0};
  Mat4 to_local{1.0};
};

// A sky_sphere as read: its pigments (the first at the bottom) and its transform.
struct SkySphereValue {
  std::vector<PigmentValue> pigments;
  Xform transform;
};

struct CsgValue;

// An object as declared or written: its shape in object space, its transform and its surface.
struct ObjectValue {
  ir::Shape shape;  // a CSG object's is an ir::Csg with no children: they are in `csg`
  std::shared_ptr<const CsgValue> csg;
  // clipped_by, each in this object's space (transforms written before it do not move it).
  std::shared_ptr<const std::vector<ObjectValue>> clips;
  // bounded_by, likewise: a ray that meets none of them (and starts outside) misses the object.
  std::shared_ptr<const std::vector<ObjectValue>> bounds;
  Xform transform;
  TextureValue texture;
  bool has_texture = false;  // a texture (or a pigment, finish) was applied
  InteriorValue interior;
  bool no_shadow = false;
  uint8_t flags = 0;  // no_image, no_reflection, double_illuminate (ir::kNoImage ...)
  bool inverse = false;
  SourceRange origin;  // where the object was written (for `object { NAME }`, that use)
};

// An object moved: its transform, and its texture with it.
void transform_object(ObjectValue& object, const Xform& x);

struct LightValue {
  Vec3 position{0.0};
  Colour colour{1, 1, 1, 0, 0};
  bool coloured = false;  // a colour was written (POV-Ray 3.7 makes a light without one black)
  SourceRange origin;
  ir::Light light;  // the kind, flags and sizes; its points and axes in world space
  // looks_like { OBJECT }: placed where the light is, with the transforms written after it, and
  // casting no shadow (POV-Ray's implied no_shadow).
  std::shared_ptr<const ObjectValue> looks_like;
};

// union, merge, intersection, difference: the children in their CSG's space, as written.
// Shared by every copy of the object (`object { NAME }`), never changed once read.
enum class CsgKind : uint8_t { Union, Merge, Intersection, Difference };
struct CsgValue {
  CsgKind kind = CsgKind::Union;
  std::vector<ObjectValue> children;
  std::vector<LightValue> lights;  // a light_source among the children moves with them
};

template <class T>
struct Located {
  T value{};
  SourceRange range;
};

// A camera's items, evaluated; the last of each kind written (SEMANTICS: they are applied in a
// fixed order whatever order they are written in).
struct CameraSpec {
  SourceRange range;  // the whole camera statement
  std::optional<Located<Vec3>> location, look_at, up, right, direction, sky;
  std::optional<Located<double>> angle;
  std::vector<Xform> transforms;
  ir::Projection projection = ir::Projection::Perspective;
  std::optional<double> v_angle;  // spherical: angle H, V
};

// ---- what the language cannot do in povc yet -------------------------------------------------

// A feature povc does not have yet, met while reading a value: the value is unusable, and it is
// reported only where the scene uses it (so that a whole include file loads).
struct Unsupported {
  std::string feature;      // "pattern 'marble'", "the 'union' object", ...
  SourceRange where;        // where the feature is written
  std::vector<Note> trail;  // the declarations it reached the use through
};

// ---- names -----------------------------------------------------------------------------------

struct Symbol;
struct SymbolSlot;
struct MacroDef;
struct FileHandle;

// `array[N]...`: any number of dimensions, elements of one kind, unset until declared.
struct ArrayValue {
  std::vector<int> sizes;
  std::vector<std::shared_ptr<Symbol>> elements;  // row-major; null: not set
};

enum class Kind {
  Float,
  Vector,
  Colour,
  String,
  Array,
  Pigment,
  Finish,
  Texture,
  Interior,
  Material,
  ColourMap,
  PigmentMap,
  SkySphere,
  Fog,
  Normal,
  Object,
  Light,
  Camera,
  Transform,
  Macro,
  Function,  // `function { ... }` (trace/function.h)
  File,
  Unsupported,  // a value that uses a feature povc does not have yet
  Invalid,      // a value whose declaration failed: its uses are not reported again
};

// "a float", "an interior", ...
const char* kind_phrase(Kind k);

inline bool kind_is_numeric(Kind k) { return k == Kind::Float || k == Kind::Vector || k == Kind::Colour; }

inline Kind kind_of(const Value& v) {
  switch (v.kind) {
    case NumKind::Float: return Kind::Float;
    case NumKind::Vector: return Kind::Vector;
    case NumKind::Colour: return Kind::Colour;
  }
  return Kind::Float;
}

// A large value kept out of line in a Symbol (a symbol is copied and moved at every
// declaration and every macro argument; most are numbers): read as the value itself.
template <class T>
class Boxed {
 public:
  Boxed(T value) : p_(std::make_shared<const T>(std::move(value))) {}  // NOLINT: stores any T
  operator const T&() const { return *p_; }                            // NOLINT: reads as a T
  const T& get() const { return *p_; }

 private:
  std::shared_ptr<const T> p_;
};

struct Symbol {
  Kind kind = Kind::Invalid;
  SourceRange declared;  // the name in its (latest) declaration
  std::variant<std::monostate, Value, std::string, std::shared_ptr<ArrayValue>, PigmentValue,
               Boxed<FinishValue>, Boxed<TextureValue>, InteriorValue, Boxed<MaterialValue>, std::shared_ptr<const NormalValue>, Boxed<MapValue>, Boxed<SkySphereValue>,
               Boxed<ir::Fog>, std::shared_ptr<const ObjectValue>, Boxed<LightValue>, Boxed<CameraSpec>,
               Boxed<Xform>, std::shared_ptr<const MacroDef>, std::shared_ptr<const ir::Function>, std::shared_ptr<FileHandle>, Boxed<Unsupported>>
      value;
};

// `#macro NAME (PARAMS) BODY #end`: the body is the tokens between the parameters and the #end
// of the file (or run) that defines it, which the definition keeps alive.
struct MacroDef {
  std::string name;
  std::vector<std::string> params;
  // The parameters' slots in the symbol table, found at the first call (as the binding of that
  // call makes them) and kept for the next.
  mutable std::vector<SymbolSlot*> param_slots;
  std::shared_ptr<const ast::TokenFile> file;
  uint32_t body_begin = 0;
  uint32_t body_end = 0;  // the macro's #end
  SourceRange declared;
};

}  // namespace povc::lower
