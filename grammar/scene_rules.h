// Statement, object and modifier rules. Rules are small named structs so that each point where
// the language requires something has its own entry in the error table (errors.h).
#pragma once

#include "ast/scene.h"
#include "grammar/expr_rules.h"

namespace povc::grammar {

// ---- blocks ----------------------------------------------------------------------------------
// A context names a block and the keywords allowed in it (for messages and suggestions).

#define POVC_CTX(tag, noun, list, object)                             \
  struct tag {                                                        \
    static constexpr const char* name = noun;                         \
    static constexpr std::span<const std::string_view> allowed{list}; \
    static constexpr bool is_object = object;                         \
  }

POVC_CTX(ctx_sphere, "sphere", keywords::kObjectModifier, true);
POVC_CTX(ctx_box, "box", keywords::kObjectModifier, true);
POVC_CTX(ctx_cylinder, "cylinder", keywords::kCylinderModifier, true);
POVC_CTX(ctx_cone, "cone", keywords::kCylinderModifier, true);
POVC_CTX(ctx_plane, "plane", keywords::kObjectModifier, true);
POVC_CTX(ctx_quadric, "quadric", keywords::kObjectModifier, true);
POVC_CTX(ctx_triangle, "triangle", keywords::kObjectModifier, true);
POVC_CTX(ctx_smooth_triangle, "smooth_triangle", keywords::kObjectModifier, true);
POVC_CTX(ctx_object, "object", keywords::kObject, true);
POVC_CTX(ctx_pigment, "pigment", keywords::kPigment, false);
POVC_CTX(ctx_finish, "finish", keywords::kFinish, false);
POVC_CTX(ctx_texture, "texture", keywords::kTexture, false);
POVC_CTX(ctx_interior, "interior", keywords::kInterior, false);
POVC_CTX(ctx_camera, "camera", keywords::kCamera, false);
POVC_CTX(ctx_light, "light_source", keywords::kLight, false);
POVC_CTX(ctx_global, "global_settings", keywords::kGlobal, false);
POVC_CTX(ctx_background, "background", keywords::kBackground, false);

template <typename Ctx>
struct block_open : punct<'{'> {};
template <typename Ctx>
struct block_close : punct<'}'> {};

// A value after a keyword: `phong 0.5`, `location <0, 1, -3>`. Kw gives the message its word.
template <typename Kw>
struct value_after : expr {};
template <typename Kw>
struct color_after : color_item {};

// A declared name at the start of a block (`finish { F_Gloss phong 1 }`, `object { Thing }`) is
// followed by a keyword, the closing brace or the end of the file. Anything else (`phong_siz 3`,
// `pigmnt { ... }`) means the word is a misspelled keyword, which the block then reports.
struct base_name : pegtl::seq<identifier, pegtl::at<pegtl::sor<pegtl::one<'}'>, reserved_word, pegtl::eof>>> {
};

// In a light_source or a background a name cannot be followed by a colour keyword: `colr rgb 1`
// is a misspelled `color`, not a declared colour, and is refused so that it is reported as one.
struct misspelled_color : pegtl::seq<identifier, pegtl::sor<color_keyword, color_form>> {};

// ---- transforms ------------------------------------------------------------------------------

POVC_KW(kw_translate, "translate");
POVC_KW(kw_rotate, "rotate");
POVC_KW(kw_scale, "scale");
POVC_KW(kw_matrix, "matrix");
template <ast::TransformKind K, typename Kw>
struct transform_as : pegtl::seq<Kw, value_after<Kw>> {};
struct transform : pegtl::sor<transform_as<ast::TransformKind::Translate, kw_translate>,
                              transform_as<ast::TransformKind::Rotate, kw_rotate>,
                              transform_as<ast::TransformKind::Scale, kw_scale>,
                              transform_as<ast::TransformKind::Matrix, kw_matrix>> {};

// ---- pigment, finish, texture, interior -------------------------------------------------------

POVC_KW(kw_pigment, "pigment");
struct pigment_color : color_item {};
struct pigment_block
    : pegtl::seq<kw_pigment, block_open<ctx_pigment>, pegtl::star<pigment_color>, block_close<ctx_pigment>> {
};

POVC_KW(kw_finish, "finish");
POVC_KW(kw_ambient, "ambient");
POVC_KW(kw_diffuse, "diffuse");
POVC_KW(kw_brilliance, "brilliance");
POVC_KW(kw_phong, "phong");
POVC_KW(kw_phong_size, "phong_size");
POVC_KW(kw_specular, "specular");
POVC_KW(kw_roughness, "roughness");
POVC_KW(kw_metallic, "metallic");
POVC_KW(kw_reflection, "reflection");
POVC_KW(kw_refraction, "refraction");
POVC_KW(kw_ior, "ior");
// `Field` is the Finish member the item fills; Value reads a float or a colour.
template <typename Kw, ast::Optional<ast::Item> ast::Finish::*Field, typename Value = value_after<Kw>>
struct finish_item : pegtl::seq<Kw, Value> {};
struct metallic_amount : expr {};
struct finish_metallic : pegtl::seq<kw_metallic, pegtl::opt<metallic_amount>> {};
struct finish_base : base_name {};
struct finish_entry
    : pegtl::sor<finish_item<kw_ambient, &ast::Finish::ambient, color_after<kw_ambient>>,
                 finish_item<kw_diffuse, &ast::Finish::diffuse>,
                 finish_item<kw_brilliance, &ast::Finish::brilliance>,
                 finish_item<kw_phong_size, &ast::Finish::phong_size>,
                 finish_item<kw_phong, &ast::Finish::phong>, finish_item<kw_specular, &ast::Finish::specular>,
                 finish_item<kw_roughness, &ast::Finish::roughness>, finish_metallic,
                 finish_item<kw_reflection, &ast::Finish::reflection, color_after<kw_reflection>>,
                 finish_item<kw_refraction, &ast::Finish::refraction>,
                 finish_item<kw_ior, &ast::Finish::ior>> {};
struct finish_block : pegtl::seq<kw_finish, block_open<ctx_finish>, pegtl::opt<finish_base>,
                                 pegtl::star<finish_entry>, block_close<ctx_finish>> {};

POVC_KW(kw_texture, "texture");
struct texture_base : base_name {};
struct texture_pigment : pigment_block {};
struct texture_finish : finish_block {};
struct texture_block
    : pegtl::seq<kw_texture, block_open<ctx_texture>, pegtl::opt<texture_base>,
                 pegtl::star<pegtl::sor<texture_pigment, texture_finish>>, block_close<ctx_texture>> {};

POVC_KW(kw_interior, "interior");
struct interior_base : base_name {};
struct interior_ior : pegtl::seq<kw_ior, value_after<kw_ior>> {};
struct interior_block : pegtl::seq<kw_interior, block_open<ctx_interior>, pegtl::opt<interior_base>,
                                   pegtl::star<interior_ior>, block_close<ctx_interior>> {};

// ---- objects ---------------------------------------------------------------------------------

POVC_KW(kw_open, "open");
POVC_KW(kw_no_shadow, "no_shadow");
struct object_pigment : pigment_block {};
struct object_finish : finish_block {};
struct object_texture : texture_block {};
struct object_interior : interior_block {};
struct object_transform : transform {};
struct object_open : kw_open {};
struct object_no_shadow : kw_no_shadow {};

template <bool AllowOpen>
struct object_modifier : pegtl::sor<object_pigment, object_finish, object_texture, object_interior,
                                    object_transform, object_no_shadow> {};
template <>
struct object_modifier<true> : pegtl::sor<object_pigment, object_finish, object_texture, object_interior,
                                          object_transform, object_no_shadow, object_open> {};

template <typename Ctx>
struct object_tail
    : pegtl::seq<pegtl::star<object_modifier<Ctx::allowed.size() == keywords::kCylinderModifier.size()>>,
                 block_close<Ctx>> {};

// One parameter of a shape: the Shape member it fills. `Kind` picks the message.
template <typename Shape, ast::ExprPtr Shape::*Member>
struct shape_param : expr {};
template <typename Shape, int Index>
struct shape_separator : comma {};

POVC_KW(kw_sphere, "sphere");
struct sphere : pegtl::seq<kw_sphere, block_open<ctx_sphere>, shape_param<ast::Sphere, &ast::Sphere::center>,
                           shape_separator<ast::Sphere, 0>, shape_param<ast::Sphere, &ast::Sphere::radius>,
                           object_tail<ctx_sphere>> {};

POVC_KW(kw_box, "box");
struct box : pegtl::seq<kw_box, block_open<ctx_box>, shape_param<ast::Box, &ast::Box::corner1>,
                        shape_separator<ast::Box, 0>, shape_param<ast::Box, &ast::Box::corner2>,
                        object_tail<ctx_box>> {};

POVC_KW(kw_cylinder, "cylinder");
struct cylinder
    : pegtl::seq<kw_cylinder, block_open<ctx_cylinder>, shape_param<ast::Cylinder, &ast::Cylinder::base>,
                 shape_separator<ast::Cylinder, 0>, shape_param<ast::Cylinder, &ast::Cylinder::cap>,
                 shape_separator<ast::Cylinder, 1>, shape_param<ast::Cylinder, &ast::Cylinder::radius>,
                 object_tail<ctx_cylinder>> {};

POVC_KW(kw_cone, "cone");
struct cone : pegtl::seq<kw_cone, block_open<ctx_cone>, shape_param<ast::Cone, &ast::Cone::base>,
                         shape_separator<ast::Cone, 0>, shape_param<ast::Cone, &ast::Cone::base_radius>,
                         shape_separator<ast::Cone, 1>, shape_param<ast::Cone, &ast::Cone::cap>,
                         shape_separator<ast::Cone, 2>, shape_param<ast::Cone, &ast::Cone::cap_radius>,
                         object_tail<ctx_cone>> {};

POVC_KW(kw_plane, "plane");
struct plane : pegtl::seq<kw_plane, block_open<ctx_plane>, shape_param<ast::Plane, &ast::Plane::normal>,
                          shape_separator<ast::Plane, 0>, shape_param<ast::Plane, &ast::Plane::distance>,
                          object_tail<ctx_plane>> {};

POVC_KW(kw_quadric, "quadric");
struct quadric : pegtl::seq<kw_quadric, block_open<ctx_quadric>,
                            shape_param<ast::Quadric, &ast::Quadric::abc>, shape_separator<ast::Quadric, 0>,
                            shape_param<ast::Quadric, &ast::Quadric::def>, shape_separator<ast::Quadric, 1>,
                            shape_param<ast::Quadric, &ast::Quadric::ghi>, shape_separator<ast::Quadric, 2>,
                            shape_param<ast::Quadric, &ast::Quadric::j>, object_tail<ctx_quadric>> {};

// Triangle corners and normals are arrays; Index picks the element (normals from 3).
template <typename Shape, int Index>
struct vertex_param : expr {};

POVC_KW(kw_triangle, "triangle");
struct triangle : pegtl::seq<kw_triangle, block_open<ctx_triangle>, vertex_param<ast::Triangle, 0>,
                             shape_separator<ast::Triangle, 0>, vertex_param<ast::Triangle, 1>,
                             shape_separator<ast::Triangle, 1>, vertex_param<ast::Triangle, 2>,
                             object_tail<ctx_triangle>> {};

POVC_KW(kw_smooth_triangle, "smooth_triangle");
struct smooth_triangle
    : pegtl::seq<kw_smooth_triangle, block_open<ctx_smooth_triangle>, vertex_param<ast::SmoothTriangle, 0>,
                 shape_separator<ast::SmoothTriangle, 0>, vertex_param<ast::SmoothTriangle, 3>,
                 shape_separator<ast::SmoothTriangle, 1>, vertex_param<ast::SmoothTriangle, 1>,
                 shape_separator<ast::SmoothTriangle, 2>, vertex_param<ast::SmoothTriangle, 4>,
                 shape_separator<ast::SmoothTriangle, 3>, vertex_param<ast::SmoothTriangle, 2>,
                 shape_separator<ast::SmoothTriangle, 4>, vertex_param<ast::SmoothTriangle, 5>,
                 object_tail<ctx_smooth_triangle>> {};

struct any_object;
POVC_KW(kw_object, "object");
struct wrapped_object;
struct object_ref : base_name {};
struct object_body : pegtl::sor<wrapped_object, object_ref> {};
struct object_stmt : pegtl::seq<kw_object, block_open<ctx_object>, object_body, object_tail<ctx_object>> {};

struct any_object
    : pegtl::sor<sphere, box, cylinder, cone, plane, quadric, triangle, smooth_triangle, object_stmt> {};
struct wrapped_object : nested<any_object> {};

// ---- statements ------------------------------------------------------------------------------

POVC_KW(kw_camera, "camera");
POVC_KW(kw_location, "location");
POVC_KW(kw_look_at, "look_at");
POVC_KW(kw_up, "up");
POVC_KW(kw_right, "right");
POVC_KW(kw_direction, "direction");
POVC_KW(kw_sky, "sky");
POVC_KW(kw_angle, "angle");
POVC_KW(kw_perspective, "perspective");
template <ast::CameraItemKind K, typename Kw>
struct camera_item : pegtl::seq<Kw, value_after<Kw>> {};
struct camera_perspective : kw_perspective {};
struct camera_transform : transform {};
struct camera_entry
    : pegtl::sor<camera_item<ast::CameraItemKind::Location, kw_location>,
                 camera_item<ast::CameraItemKind::LookAt, kw_look_at>,
                 camera_item<ast::CameraItemKind::Up, kw_up>,
                 camera_item<ast::CameraItemKind::Right, kw_right>,
                 camera_item<ast::CameraItemKind::Direction, kw_direction>,
                 camera_item<ast::CameraItemKind::Sky, kw_sky>,
                 camera_item<ast::CameraItemKind::Angle, kw_angle>, camera_perspective, camera_transform> {};
struct camera
    : pegtl::seq<kw_camera, block_open<ctx_camera>, pegtl::star<camera_entry>, block_close<ctx_camera>> {};

POVC_KW(kw_light_source, "light_source");
struct light_location : expr {};
struct light_color : pegtl::seq<pegtl::not_at<misspelled_color>, color_item> {};
struct light_transform : transform {};
struct light_source
    : pegtl::seq<kw_light_source, block_open<ctx_light>, light_location, pegtl::opt<comma>,
                 pegtl::star<pegtl::sor<light_transform, light_color>>, block_close<ctx_light>> {};

POVC_KW(kw_global_settings, "global_settings");
POVC_KW(kw_ambient_light, "ambient_light");
POVC_KW(kw_max_trace_level, "max_trace_level");
POVC_KW(kw_adc_bailout, "adc_bailout");
POVC_KW(kw_assumed_gamma, "assumed_gamma");
template <typename Kw, ast::Optional<ast::Item> ast::GlobalSettings::*Field, typename Value = value_after<Kw>>
struct global_item : pegtl::seq<Kw, Value> {};
struct global_entry
    : pegtl::sor<
          global_item<kw_ambient_light, &ast::GlobalSettings::ambient_light, color_after<kw_ambient_light>>,
          global_item<kw_max_trace_level, &ast::GlobalSettings::max_trace_level>,
          global_item<kw_adc_bailout, &ast::GlobalSettings::adc_bailout>,
          global_item<kw_assumed_gamma, &ast::GlobalSettings::assumed_gamma>> {};
struct global_settings : pegtl::seq<kw_global_settings, block_open<ctx_global>, pegtl::star<global_entry>,
                                    block_close<ctx_global>> {};

POVC_KW(kw_background, "background");
struct background_color : pegtl::seq<pegtl::not_at<misspelled_color>, color_item> {};
struct background
    : pegtl::seq<kw_background, block_open<ctx_background>, background_color, block_close<ctx_background>> {};

// #declare NAME = VALUE [;]   #local NAME = VALUE [;]   #version F [;]
POVC_KW(kw_declare, "declare");
POVC_KW(kw_local, "local");
POVC_KW(kw_version, "version");
struct declare_name : identifier {};
struct declare_equals : punct<'='> {};
struct declared_pigment : pigment_block {};
struct declared_finish : finish_block {};
struct declared_texture : texture_block {};
struct declared_interior : interior_block {};
struct declared_object : any_object {};
struct declared_expr : color_item {};
struct declare_value : pegtl::sor<declared_pigment, declared_finish, declared_texture, declared_interior,
                                  declared_object, declared_expr> {};
struct declare_keyword : pegtl::sor<kw_declare, kw_local> {};
struct directive_semicolon : semicolon {};
struct declare : pegtl::seq<declare_keyword, declare_name, declare_equals, declare_value,
                            pegtl::opt<directive_semicolon>> {};
struct version_value : expr {};
struct version : pegtl::seq<kw_version, version_value, pegtl::opt<directive_semicolon>> {};
struct directive_name : pegtl::sor<declare, version> {};
struct directive : pegtl::seq<pegtl::one<'#'>, sep, directive_name> {};

struct top_object : any_object {};
struct statement : pegtl::sor<camera, light_source, global_settings, background, directive, top_object> {};
struct scene_end : pegtl::eof {};
struct scene : pegtl::seq<sep, pegtl::star<statement>, scene_end> {};

}  // namespace povc::grammar
