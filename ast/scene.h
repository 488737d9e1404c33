// The scene as written: one type per construct, every node with its source range. No defaults
// are filled in here; an item that was not written is an empty ast::Optional.
#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "ast/expr.h"
#include "ast/optional.h"
#include "ast/source.h"

namespace povc::ast {

// A name as written at a use site (`pigment { Red_Pig }`), with its position; a view into the
// SourceFile.
struct Ident {
  std::string_view name;
  SourceRange range;
};

// One `keyword value` item: the value and the range of the whole item.
struct Item {
  SourceRange range;
  ExprPtr value;
};

// ---- transforms ----------------------------------------------------------------------------

enum class TransformKind { Translate, Rotate, Scale, Matrix };

struct Transform {
  SourceRange range;
  TransformKind kind = TransformKind::Translate;
  ExprPtr value;  // a vector (a float for scale); for matrix a 12-component VectorLiteral
};

// ---- surface description -------------------------------------------------------------------

// `pigment { ... }`. Each colour item is an expression; the first may be a bare name that lower/
// resolves to a declared pigment (reuse) or a declared colour.
struct PigmentColor {
  SourceRange range;
  bool color_keyword = false;  // written with `color`/`colour` in front (so it is not a pigment name)
  ExprPtr value;
};

struct Pigment {
  SourceRange range;
  List<PigmentColor> colors;
};

// `metallic` takes an optional amount.
struct Metallic {
  SourceRange range;
  ExprPtr amount;  // null for a bare `metallic`
};

struct Finish {
  SourceRange range;
  Optional<Ident> base;    // `finish { F_Name ... }`
  Optional<Item> ambient;  // float or colour
  Optional<Item> diffuse;
  Optional<Item> brilliance;
  Optional<Item> phong;
  Optional<Item> phong_size;
  Optional<Item> specular;
  Optional<Item> roughness;
  Optional<Metallic> metallic;
  Optional<Item> reflection;  // float or colour
  Optional<Item> refraction;  // POV-Ray 3.1 form, folded into the interior by lower/
  Optional<Item> ior;         // POV-Ray 3.1 form, folded into the interior by lower/
};

struct Interior {
  SourceRange range;
  Optional<Ident> base;
  Optional<Item> ior;
};

// `texture { [NAME] pigment {...} finish {...} }`; items in written order.
struct Texture {
  SourceRange range;
  Optional<Ident> base;
  List<std::variant<Pigment, Finish>> items;
};

// ---- objects -------------------------------------------------------------------------------

struct Object;
using ObjectPtr = std::unique_ptr<Object>;

struct Sphere {
  ExprPtr center, radius;
};
struct Box {
  ExprPtr corner1, corner2;
};
struct Cylinder {
  ExprPtr base, cap, radius;
};
struct Cone {
  ExprPtr base, base_radius, cap, cap_radius;
};
struct Plane {
  ExprPtr normal, distance;
};
// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0
struct Quadric {
  ExprPtr abc, def, ghi, j;
};
struct Triangle {
  ExprPtr corners[3];
};
struct SmoothTriangle {
  ExprPtr corners[3];
  ExprPtr normals[3];
};
// `object { NAME modifiers }`
struct ObjectRef {
  Ident name;
};
// `object { sphere {...} modifiers }`
struct ObjectWrap {
  ObjectPtr inner;
};

struct OpenFlag {
  SourceRange range;
};
struct NoShadowFlag {
  SourceRange range;
};

// Object modifiers in written order: transforms compose in this order, and a later surface item
// modifies what an earlier one set.
using Modifier = std::variant<Pigment, Finish, Texture, Interior, Transform, OpenFlag, NoShadowFlag>;

using Shape = std::variant<Sphere, Box, Cylinder, Cone, Plane, Quadric, Triangle, SmoothTriangle, ObjectRef,
                           ObjectWrap>;

struct Object {
  POVC_POOLED_NODE
  SourceRange range;          // the whole object, keyword to closing brace
  SourceRange keyword_range;  // `sphere`, `box`, ...
  SourceRange open_brace;     // for "opened here" notes
  Shape shape;
  List<Modifier> modifiers;
};

const char* shape_keyword(const Shape& s);

// ---- statements ----------------------------------------------------------------------------

enum class CameraItemKind { Location, LookAt, Up, Right, Direction, Sky, Angle, Perspective };

struct CameraItem {
  SourceRange range;
  CameraItemKind kind = CameraItemKind::Location;
  ExprPtr value;  // null for `perspective`
};

struct Camera {
  SourceRange range;
  List<std::variant<CameraItem, Transform>> items;  // in written order
};

struct LightSource {
  SourceRange range;
  ExprPtr location;
  Optional<PigmentColor> color;  // the last colour written
  List<Transform> transforms;
};

struct GlobalSettings {
  SourceRange range;
  Optional<Item> ambient_light;
  Optional<Item> max_trace_level;
  Optional<Item> adc_bailout;
  Optional<Item> assumed_gamma;
};

struct Background {
  SourceRange range;
  PigmentColor color;
};

// `#declare NAME = VALUE` / `#local NAME = VALUE`.
struct Declare {
  SourceRange range;
  bool local = false;
  Ident name;
  std::variant<ExprPtr, Pigment, Finish, Texture, Interior, ObjectPtr> value;
};

struct Version {
  SourceRange range;
  ExprPtr value;
};

using Statement = std::variant<Camera, LightSource, GlobalSettings, Background, Declare, Version, ObjectPtr>;

struct Scene {
  uint32_t file = 0;           // the Diagnostics file id of the main scene file
  List<Statement> statements;  // on the pools too: a run of a streamed parse is all in its arena
};

}  // namespace povc::ast
