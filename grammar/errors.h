// The error-message table: every point where the language requires something has an entry, and
// a rule with an entry raises a SyntaxError when it fails (PEGTL's must_if idea). No raw rule
// name can reach a user: a rule without an entry simply fails and lets its caller decide.
#pragma once

#include "grammar/scene_rules.h"

namespace povc::grammar {

// A rule with an entry has a static `info`, its message; the primary template has none.
template <typename Rule>
struct error_for {};

#define POVC_ERROR(rule, ...)                     \
  template <>                                     \
  struct error_for<rule> {                        \
    static constexpr ErrorInfo info{__VA_ARGS__}; \
  }

// Expressions
POVC_ERROR(paren_inner, "expected an expression after '('");
POVC_ERROR(paren_close, "expected ')' to close the '('", nullptr, {}, nullptr, true);
POVC_ERROR(vector_component, "expected a vector component (a number or an expression)");
POVC_ERROR(vector_close, "expected ',' or '>' in a vector", nullptr, {}, nullptr, true);
POVC_ERROR(call_open, "expected '(' after the function name");
POVC_ERROR(call_argument, "expected an argument of the function");
POVC_ERROR(call_close, "expected ',' or ')' after a function argument", nullptr, {}, nullptr, true);

POVC_ERROR(signed_operand, "expected an expression after the sign");
template <typename Kw>
struct error_for<color_operand<Kw>> {
  static constexpr ErrorInfo info{
      "expected a colour value after '{}' (a vector such as <1, 0, 0>, or a float)", Kw::text};
};
template <typename Kw>
struct error_for<channel_value<Kw>> {
  static constexpr ErrorInfo info{"expected a value after '{}'", Kw::text};
};
POVC_ERROR(unknown_function, "unknown function", "function", kFunctions);
POVC_ERROR(malformed_number, "malformed number", "number", {},
           "numbers are written like 1, .5, 1., 2.5e-3 or 1E3");
POVC_ERROR(color_after_keyword, "expected a colour after 'color' (such as rgb <1, 0, 0>)");

template <char Op, typename Operand>
struct error_for<operand_after<Op, Operand>> {
  static constexpr char op[2] = {Op, 0};
  static constexpr ErrorInfo info{"expected an expression after '{}'", op};
};

// Blocks
template <typename Ctx>
struct error_for<block_open<Ctx>> {
  static constexpr ErrorInfo info{"expected '{{' after '{}'", Ctx::name};
};
template <typename Ctx>
struct error_for<block_close<Ctx>> {
  static constexpr ErrorInfo info{"expected '}}' to close the {}", Ctx::name, Ctx::allowed, nullptr, true};
};
template <typename Kw>
struct error_for<value_after<Kw>> {
  static constexpr ErrorInfo info{"expected a value after '{}'", Kw::text};
};
template <typename Kw>
struct error_for<color_after<Kw>> {
  static constexpr ErrorInfo info{"expected a colour or a float after '{}'", Kw::text};
};

// Shapes
inline constexpr const char* kSphereHelp =
    "a sphere needs a center and a radius: sphere { <x, y, z>, radius }";
using error_point_1 = shape_param<ast::Sphere, &ast::Sphere::center>;
POVC_ERROR(error_point_1, "expected the center of the sphere (a vector such as <0, 1, 0>)", nullptr, {},
           kSphereHelp);
using error_point_2 = shape_separator<ast::Sphere, 0>;
POVC_ERROR(error_point_2, "expected ',' between the center and the radius of a sphere", nullptr, {},
           kSphereHelp);
using error_point_3 = shape_param<ast::Sphere, &ast::Sphere::radius>;
POVC_ERROR(error_point_3, "expected the radius of the sphere (a float)", nullptr, {}, kSphereHelp);

inline constexpr const char* kBoxHelp =
    "a box is given by two opposite corners: box { <x1, y1, z1>, <x2, y2, z2> }";
using error_point_4 = shape_param<ast::Box, &ast::Box::corner1>;
POVC_ERROR(error_point_4, "expected the first corner of the box (a vector)", nullptr, {}, kBoxHelp);
using error_point_5 = shape_separator<ast::Box, 0>;
POVC_ERROR(error_point_5, "expected ',' between the two corners of a box", nullptr, {}, kBoxHelp);
using error_point_6 = shape_param<ast::Box, &ast::Box::corner2>;
POVC_ERROR(error_point_6, "expected the second corner of the box (a vector)", nullptr, {}, kBoxHelp);

inline constexpr const char* kCylinderHelp =
    "a cylinder needs two end points and a radius: cylinder { <base>, <cap>, radius }";
using error_point_7 = shape_param<ast::Cylinder, &ast::Cylinder::base>;
POVC_ERROR(error_point_7, "expected the base point of the cylinder (a vector)", nullptr, {}, kCylinderHelp);
using error_point_8 = shape_separator<ast::Cylinder, 0>;
POVC_ERROR(error_point_8, "expected ',' between the base and the cap of a cylinder", nullptr, {},
           kCylinderHelp);
using error_point_9 = shape_param<ast::Cylinder, &ast::Cylinder::cap>;
POVC_ERROR(error_point_9, "expected the cap point of the cylinder (a vector)", nullptr, {}, kCylinderHelp);
using error_point_10 = shape_separator<ast::Cylinder, 1>;
POVC_ERROR(error_point_10, "expected ',' between the cap and the radius of a cylinder", nullptr, {},
           kCylinderHelp);
using error_point_11 = shape_param<ast::Cylinder, &ast::Cylinder::radius>;
POVC_ERROR(error_point_11, "expected the radius of the cylinder (a float)", nullptr, {}, kCylinderHelp);

inline constexpr const char* kConeHelp =
    "a cone needs two end points, each with a radius: cone { <base>, base_radius, <cap>, cap_radius }";
using error_point_12 = shape_param<ast::Cone, &ast::Cone::base>;
POVC_ERROR(error_point_12, "expected the base point of the cone (a vector)", nullptr, {}, kConeHelp);
using error_point_13 = shape_separator<ast::Cone, 0>;
POVC_ERROR(error_point_13, "expected ',' between the base point and the base radius of a cone", nullptr, {},
           kConeHelp);
using error_point_14 = shape_param<ast::Cone, &ast::Cone::base_radius>;
POVC_ERROR(error_point_14, "expected the base radius of the cone (a float)", nullptr, {}, kConeHelp);
using error_point_15 = shape_separator<ast::Cone, 1>;
POVC_ERROR(error_point_15, "expected ',' between the base radius and the cap point of a cone", nullptr, {},
           kConeHelp);
using error_point_16 = shape_param<ast::Cone, &ast::Cone::cap>;
POVC_ERROR(error_point_16, "expected the cap point of the cone (a vector)", nullptr, {}, kConeHelp);
using error_point_17 = shape_separator<ast::Cone, 2>;
POVC_ERROR(error_point_17, "expected ',' between the cap point and the cap radius of a cone", nullptr, {},
           kConeHelp);
using error_point_18 = shape_param<ast::Cone, &ast::Cone::cap_radius>;
POVC_ERROR(error_point_18, "expected the cap radius of the cone (a float)", nullptr, {}, kConeHelp);

inline constexpr const char* kPlaneHelp =
    "a plane is given by its normal and its distance: plane { <0, 1, 0>, 0 }";
using error_point_19 = shape_param<ast::Plane, &ast::Plane::normal>;
POVC_ERROR(error_point_19, "expected the normal of the plane (a vector)", nullptr, {}, kPlaneHelp);
using error_point_20 = shape_separator<ast::Plane, 0>;
POVC_ERROR(error_point_20, "expected ',' between the normal and the distance of a plane", nullptr, {},
           kPlaneHelp);
using error_point_21 = shape_param<ast::Plane, &ast::Plane::distance>;
POVC_ERROR(error_point_21, "expected the distance of the plane (a float)", nullptr, {}, kPlaneHelp);

inline constexpr const char* kQuadricHelp =
    "a quadric has four parts: quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }";
using error_point_22 = shape_param<ast::Quadric, &ast::Quadric::abc>;
POVC_ERROR(error_point_22, "expected the squared-term coefficients <A, B, C> of the quadric", nullptr, {},
           kQuadricHelp);
using error_point_23 = shape_separator<ast::Quadric, 0>;
POVC_ERROR(error_point_23, "expected ',' after <A, B, C> in a quadric", nullptr, {}, kQuadricHelp);
using error_point_24 = shape_param<ast::Quadric, &ast::Quadric::def>;
POVC_ERROR(error_point_24, "expected the mixed-term coefficients <D, E, F> of the quadric", nullptr, {},
           kQuadricHelp);
using error_point_25 = shape_separator<ast::Quadric, 1>;
POVC_ERROR(error_point_25, "expected ',' after <D, E, F> in a quadric", nullptr, {}, kQuadricHelp);
using error_point_26 = shape_param<ast::Quadric, &ast::Quadric::ghi>;
POVC_ERROR(error_point_26, "expected the linear-term coefficients <G, H, I> of the quadric", nullptr, {},
           kQuadricHelp);
using error_point_27 = shape_separator<ast::Quadric, 2>;
POVC_ERROR(error_point_27, "expected ',' after <G, H, I> in a quadric", nullptr, {}, kQuadricHelp);
using error_point_28 = shape_param<ast::Quadric, &ast::Quadric::j>;
POVC_ERROR(error_point_28, "expected the constant term J of the quadric (a float)", nullptr, {},
           kQuadricHelp);

inline constexpr const char* kTriangleHelp = "a triangle has three corners: triangle { <a>, <b>, <c> }";
using error_point_29 = vertex_param<ast::Triangle, 0>;
POVC_ERROR(error_point_29, "expected the first corner of the triangle (a vector)", nullptr, {},
           kTriangleHelp);
using error_point_30 = vertex_param<ast::Triangle, 1>;
POVC_ERROR(error_point_30, "expected the second corner of the triangle (a vector)", nullptr, {},
           kTriangleHelp);
using error_point_31 = vertex_param<ast::Triangle, 2>;
POVC_ERROR(error_point_31, "expected the third corner of the triangle (a vector)", nullptr, {},
           kTriangleHelp);
using error_point_32 = shape_separator<ast::Triangle, 0>;
POVC_ERROR(error_point_32, "expected ',' between the corners of a triangle", nullptr, {}, kTriangleHelp);
using error_point_33 = shape_separator<ast::Triangle, 1>;
POVC_ERROR(error_point_33, "expected ',' between the corners of a triangle", nullptr, {}, kTriangleHelp);

inline constexpr const char* kSmoothHelp =
    "a smooth_triangle has three corners, each followed by its normal: smooth_triangle { <a>, <na>, <b>, "
    "<nb>, <c>, "
    "<nc> }";
using error_point_34 = vertex_param<ast::SmoothTriangle, 0>;
POVC_ERROR(error_point_34, "expected the first corner of the smooth_triangle (a vector)", nullptr, {},
           kSmoothHelp);
using error_point_35 = vertex_param<ast::SmoothTriangle, 1>;
POVC_ERROR(error_point_35, "expected the second corner of the smooth_triangle (a vector)", nullptr, {},
           kSmoothHelp);
using error_point_36 = vertex_param<ast::SmoothTriangle, 2>;
POVC_ERROR(error_point_36, "expected the third corner of the smooth_triangle (a vector)", nullptr, {},
           kSmoothHelp);
using error_point_37 = vertex_param<ast::SmoothTriangle, 3>;
POVC_ERROR(error_point_37, "expected the normal at the first corner of the smooth_triangle (a vector)",
           nullptr, {}, kSmoothHelp);
using error_point_38 = vertex_param<ast::SmoothTriangle, 4>;
POVC_ERROR(error_point_38, "expected the normal at the second corner of the smooth_triangle (a vector)",
           nullptr, {}, kSmoothHelp);
using error_point_39 = vertex_param<ast::SmoothTriangle, 5>;
POVC_ERROR(error_point_39, "expected the normal at the third corner of the smooth_triangle (a vector)",
           nullptr, {}, kSmoothHelp);
template <int Index>
struct error_for<shape_separator<ast::SmoothTriangle, Index>> {
  static constexpr ErrorInfo info{
      "expected ',' between the corners and normals of a smooth_triangle", nullptr, {}, kSmoothHelp};
};

POVC_ERROR(object_body, "expected an object or the name of a declared object after 'object {{'", "object",
           keywords::kShape, "write object { sphere { ... } } or object { Declared_Name }");

// Statements
POVC_ERROR(light_location, "expected the position of the light_source (a vector such as <10, 10, -10>)",
           nullptr, {}, "a light is written light_source { <x, y, z> color rgb <r, g, b> }");
POVC_ERROR(background_color, "expected a colour in {} (such as rgb <0.2, 0.3, 0.8>)", "background",
           keywords::kBackground);
POVC_ERROR(declare_name, "expected a name after '#declare' or '#local'", nullptr, {},
           "a name is a letter or '_' followed by letters, digits or '_', and not a keyword");
POVC_ERROR(declare_equals, "expected '=' after the declared name");
POVC_ERROR(
    declare_value,
    "expected a value to declare: a float, vector, colour, pigment, finish, texture, interior or object");
POVC_ERROR(version_value, "expected a version number after '#version', such as 3.7");
POVC_ERROR(directive_name, "expected a directive after '#': #declare, #local or #version", "directive",
           keywords::kDirective);
POVC_ERROR(scene_end,
           "expected a statement: an object, light_source, camera, global_settings, background or #declare",
           nullptr, keywords::kStatement);

#undef POVC_ERROR

}  // namespace povc::grammar
