// Actions: build the AST in the Builder as rules succeed. Every rule after a keyword is required
// (the error table makes it so), so no action runs on input that is later backtracked over.
#pragma once

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "grammar/builder.h"
#include "grammar/decimal.h"
#include "grammar/scene_rules.h"

namespace povc::grammar {

template <typename Rule>
struct action : pegtl::nothing<Rule> {};

namespace detail {

inline bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The range of the word at the start of a matched input (padded rules include trailing space).
template <typename Input>
SourceRange word_range(const Input& in, const Builder& b) {
  const char* p = in.begin();
  while (p < in.end() && is_word_char(*p)) ++p;
  return {b.file, b.offset(in.begin()), b.offset(p)};
}

template <typename Input>
ast::Ident ident(const Input& in, const Builder& b) {
  const SourceRange r = word_range(in, b);
  return {std::string_view(in.begin(), r.end - r.begin), r};
}

inline double parse_number(std::string_view text, SourceRange r, Builder& b) {
  double value = 0;
  const auto [ptr, ec] = read_decimal(text, value);
  if (ec == std::errc::result_out_of_range) {
    // from_chars does not say which way it went out of range; strtod does.
    const std::string copy(text);
    errno = 0;
    value = std::strtod(copy.c_str(), nullptr);
    if (value == HUGE_VAL || value == -HUGE_VAL) {
      b.reported.push_back({Severity::Error,
                            r,
                            "number '" + copy + "' does not fit in a double",
                            {"the largest number is about 1.8e308"},
                            {}});
      return 0;
    }
  }
  return value;
}

template <typename V>
inline constexpr bool is_color_value = false;
template <typename Kw>
inline constexpr bool is_color_value<color_after<Kw>> = true;

// The value of a `keyword value` item: colour items leave theirs in pending_color.
template <typename Value>
ast::ExprPtr take_value(Builder& b) {
  if constexpr (is_color_value<Value>) {
    return std::move(b.pending_color.value);
  } else {
    return b.pop();
  }
}

inline ast::ObjectPtr pop_object(Builder& b) {
  ast::ObjectPtr o = std::move(b.objects.back());
  b.objects.pop_back();
  o->range.end = b.last_close_end;
  return o;
}

template <typename T>
T pop_block(std::vector<T>& stack, const Builder& b) {
  T t = std::move(stack.back());
  stack.pop_back();
  t.range.end = b.last_close_end;
  return t;
}

}  // namespace detail

// ---- expressions -----------------------------------------------------------------------------

template <>
struct action<number_text> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const SourceRange r = b.range(in);
    b.push(r, ast::Number{detail::parse_number(in.string_view(), r, b)});
  }
};

template <>
struct action<name_ref> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::Ident id = detail::ident(in, b);
    b.push(id.range, ast::Name{id.name});
  }
};

template <>
struct action<constant_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.push(b.range(in), ast::Name{in.string_view()});
  }
};

template <>
struct action<paren_open> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.open.push_back({b.offset(in.begin()), '(', nullptr});
  }
};

// A parenthesised expression has no node of its own: its range grows to take in the
// parentheses, so that `(a + b) / 2` starts at the '('.
template <>
struct action<paren_close> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::Expr& inner = *b.exprs.back();
    inner.range.begin = b.open.back().offset;
    inner.range.end = b.offset(in.begin()) + 1;
    b.open.pop_back();
  }
};

template <>
struct action<angle_open> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.lists.push_back({b.exprs.size(), b.offset(in.begin()), {}});
    b.open.push_back({b.offset(in.begin()), '<', nullptr});
  }
};

template <>
struct action<vector_close> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const ListMark mark = std::move(b.lists.back());
    b.lists.pop_back();
    b.open.pop_back();
    ast::VectorLiteral v;
    const uint32_t height = b.take_list(mark.stack_size, v.components);
    b.push({b.file, mark.begin, b.offset(in.begin()) + 1}, std::move(v), height);
  }
};

template <>
struct action<function_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const std::string_view word = in.string_view();
    const auto entry = std::find(kFunctions.begin(), kFunctions.end(), word);
    b.lists.push_back({b.exprs.size(), b.offset(in.begin()), *entry});
  }
};

template <>
struct action<call_open> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.open.push_back({b.offset(in.begin()), '(', nullptr});
  }
};

template <>
struct action<call_close> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ListMark mark = std::move(b.lists.back());
    b.lists.pop_back();
    b.open.pop_back();
    ast::Call c{mark.function, {}};
    const uint32_t height = b.take_list(mark.stack_size, c.args);
    b.push({b.file, mark.begin, b.offset(in.begin()) + 1}, std::move(c), height);
  }
};

template <>
struct action<color_literal> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const SourceRange kw = detail::word_range(in, b);
    const std::string_view word(in.begin(), kw.end - kw.begin);
    const ast::ColorForm form = word == "rgbft"  ? ast::ColorForm::Rgbft
                                : word == "rgbf" ? ast::ColorForm::Rgbf
                                : word == "rgbt" ? ast::ColorForm::Rgbt
                                                 : ast::ColorForm::Rgb;
    uint32_t height = 1;
    ast::ExprPtr value = b.pop_operand(height);
    const SourceRange r{b.file, kw.begin, value->range.end};
    b.push(r, ast::ColorLiteral{form, kw, std::move(value)}, height);
  }
};

template <>
struct action<member_text> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    uint32_t height = 1;
    ast::ExprPtr object = b.pop_operand(height);
    const SourceRange r{b.file, object->range.begin, b.offset(in.end())};
    b.push(r, ast::Member{std::move(object), std::string_view(in.begin() + 1, in.end())}, height);
  }
};

template <>
struct action<signed_unary> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    uint32_t height = 1;
    ast::ExprPtr operand = b.pop_operand(height);
    const SourceRange r{b.file, b.offset(in.begin()), operand->range.end};
    b.push(r, ast::Unary{*in.begin(), std::move(operand)}, height);
  }
};

template <char Op, typename Operand>
struct action<binary_tail<Op, Operand>> {
  static void apply0(Builder& b) {
    uint32_t height = 1;
    ast::ExprPtr rhs = b.pop_operand(height);
    ast::ExprPtr lhs = b.pop_operand(height);
    const SourceRange r{b.file, lhs->range.begin, rhs->range.end};
    b.push(r, ast::Binary{Op, std::move(lhs), std::move(rhs)}, height);
  }
};

template <>
struct action<channels_start> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const uint32_t at = b.offset(in.begin());
    b.push({b.file, at, at}, ast::ColorChannels{});
  }
};

template <>
struct action<channels_wrap> {
  static void apply0(Builder& b) {
    uint32_t height = 1;
    ast::ExprPtr base = b.pop_operand(height);
    const SourceRange r = base->range;
    b.push(r, ast::ColorChannels{std::move(base), {}}, height);
  }
};

template <>
struct action<channel_item> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const SourceRange kw = detail::word_range(in, b);
    const std::string_view word(in.begin(), kw.end - kw.begin);
    const ast::Channel ch = word == "red"      ? ast::Channel::Red
                            : word == "green"  ? ast::Channel::Green
                            : word == "blue"   ? ast::Channel::Blue
                            : word == "filter" ? ast::Channel::Filter
                                               : ast::Channel::Transmit;
    uint32_t height = 1;
    ast::ExprPtr value = b.pop_operand(height);
    b.heights.back() = std::max(b.heights.back(), height);
    ast::Expr& target = *b.exprs.back();
    if (target.range.begin == target.range.end) target.range.begin = kw.begin;
    target.range.end = value->range.end;
    std::get<ast::ColorChannels>(target.node).channels.push_back({ch, kw, std::move(value)});
  }
};

template <>
struct action<color_with_keyword> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::ExprPtr value = b.pop();
    b.pending_color = {{b.file, b.offset(in.begin()), value->range.end}, true, std::move(value)};
  }
};

template <>
struct action<color_bare> {
  static void apply0(Builder& b) {
    ast::ExprPtr value = b.pop();
    b.pending_color = {value->range, false, std::move(value)};
  }
};

// ---- blocks ----------------------------------------------------------------------------------

template <typename Ctx>
struct action<block_open<Ctx>> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const uint32_t at = b.offset(in.begin());
    b.open.push_back({at, '{', Ctx::name});
    if constexpr (Ctx::is_object) b.objects.back()->open_brace = {b.file, at, at + 1};
  }
};

template <typename Ctx>
struct action<block_close<Ctx>> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.open.pop_back();
    b.last_close_end = b.offset(in.begin()) + 1;
  }
};

template <ast::TransformKind K, typename Kw>
struct action<transform_as<K, Kw>> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::ExprPtr value = b.pop();
    b.pending_transform = {{b.file, b.offset(in.begin()), value->range.end}, K, std::move(value)};
  }
};

// ---- pigment, finish, texture, interior -------------------------------------------------------

template <>
struct action<kw_pigment_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.pigments.push_back({b.range(in), {}});
  }
};

template <>
struct action<pigment_color> {
  static void apply0(Builder& b) { b.pigments.back().colors.push_back(std::move(b.pending_color)); }
};

template <>
struct action<kw_finish_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.finishes.push_back({});
    b.finishes.back().range = b.range(in);
  }
};

template <>
struct action<finish_base> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.finishes.back().base = detail::ident(in, b);
  }
};

template <typename Kw, ast::Optional<ast::Item> ast::Finish::*Field, typename Value>
struct action<finish_item<Kw, Field, Value>> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::ExprPtr value = detail::take_value<Value>(b);
    const SourceRange r{b.file, b.offset(in.begin()), value->range.end};
    b.finishes.back().*Field = ast::Item{r, std::move(value)};
  }
};

template <>
struct action<metallic_amount> {
  static void apply0(Builder& b) { b.pending_amount = b.pop(); }
};

template <>
struct action<finish_metallic> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    SourceRange r = detail::word_range(in, b);
    if (b.pending_amount) r.end = b.pending_amount->range.end;
    b.finishes.back().metallic = ast::Metallic{r, std::move(b.pending_amount)};
    b.pending_amount.reset();
  }
};

template <>
struct action<kw_texture_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.textures.push_back({b.range(in), ast::Optional<ast::Ident>{}, {}});
  }
};

template <>
struct action<texture_base> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.textures.back().base = detail::ident(in, b);
  }
};

template <>
struct action<texture_pigment> {
  static void apply0(Builder& b) { b.textures.back().items.emplace_back(detail::pop_block(b.pigments, b)); }
};

template <>
struct action<texture_finish> {
  static void apply0(Builder& b) { b.textures.back().items.emplace_back(detail::pop_block(b.finishes, b)); }
};

template <>
struct action<kw_interior_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.interiors.push_back({b.range(in), std::nullopt, std::nullopt});
  }
};

template <>
struct action<interior_base> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.interiors.back().base = detail::ident(in, b);
  }
};

template <>
struct action<interior_ior> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::ExprPtr value = b.pop();
    const SourceRange r{b.file, b.offset(in.begin()), value->range.end};
    b.interiors.back().ior = ast::Item{r, std::move(value)};
  }
};

// ---- objects ---------------------------------------------------------------------------------

template <typename Shape>
struct begin_object {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    auto o = std::make_unique<ast::Object>();
    o->keyword_range = b.range(in);
    o->range = o->keyword_range;
    o->shape = Shape{};
    b.objects.push_back(std::move(o));
  }
};

template <>
struct action<kw_sphere_word> : begin_object<ast::Sphere> {};
template <>
struct action<kw_box_word> : begin_object<ast::Box> {};
template <>
struct action<kw_cylinder_word> : begin_object<ast::Cylinder> {};
template <>
struct action<kw_cone_word> : begin_object<ast::Cone> {};
template <>
struct action<kw_plane_word> : begin_object<ast::Plane> {};
template <>
struct action<kw_quadric_word> : begin_object<ast::Quadric> {};
template <>
struct action<kw_triangle_word> : begin_object<ast::Triangle> {};
template <>
struct action<kw_smooth_triangle_word> : begin_object<ast::SmoothTriangle> {};
template <>
struct action<kw_object_word> : begin_object<ast::ObjectRef> {};

template <typename Shape, ast::ExprPtr Shape::*Member>
struct action<shape_param<Shape, Member>> {
  static void apply0(Builder& b) { std::get<Shape>(b.objects.back()->shape).*Member = b.pop(); }
};

template <typename Shape, int Index>
struct action<vertex_param<Shape, Index>> {
  static void apply0(Builder& b) {
    Shape& s = std::get<Shape>(b.objects.back()->shape);
    if constexpr (Index < 3) {
      s.corners[Index] = b.pop();
    } else {
      s.normals[Index - 3] = b.pop();
    }
  }
};

template <>
struct action<object_ref> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.objects.back()->shape = ast::ObjectRef{detail::ident(in, b)};
  }
};

template <>
struct action<wrapped_object> {
  static void apply0(Builder& b) {
    ast::ObjectPtr inner = detail::pop_object(b);
    b.objects.back()->shape = ast::ObjectWrap{std::move(inner)};
  }
};

template <>
struct action<object_pigment> {
  static void apply0(Builder& b) {
    b.objects.back()->modifiers.emplace_back(detail::pop_block(b.pigments, b));
  }
};
template <>
struct action<object_finish> {
  static void apply0(Builder& b) {
    b.objects.back()->modifiers.emplace_back(detail::pop_block(b.finishes, b));
  }
};
template <>
struct action<object_texture> {
  static void apply0(Builder& b) {
    b.objects.back()->modifiers.emplace_back(detail::pop_block(b.textures, b));
  }
};
template <>
struct action<object_interior> {
  static void apply0(Builder& b) {
    b.objects.back()->modifiers.emplace_back(detail::pop_block(b.interiors, b));
  }
};
template <>
struct action<object_transform> {
  static void apply0(Builder& b) { b.objects.back()->modifiers.emplace_back(std::move(b.pending_transform)); }
};
template <>
struct action<object_open> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.objects.back()->modifiers.emplace_back(ast::OpenFlag{detail::word_range(in, b)});
  }
};
template <>
struct action<object_no_shadow> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.objects.back()->modifiers.emplace_back(ast::NoShadowFlag{detail::word_range(in, b)});
  }
};

template <>
struct action<top_object> {
  static void apply0(Builder& b) { b.scene.statements.emplace_back(detail::pop_object(b)); }
};

// ---- statements ------------------------------------------------------------------------------

template <>
struct action<kw_camera_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.camera = ast::Camera{b.range(in), {}};
  }
};

template <ast::CameraItemKind K, typename Kw>
struct action<camera_item<K, Kw>> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::ExprPtr value = b.pop();
    const SourceRange r{b.file, b.offset(in.begin()), value->range.end};
    b.camera.items.emplace_back(ast::CameraItem{r, K, std::move(value)});
  }
};

template <>
struct action<camera_perspective> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.camera.items.emplace_back(
        ast::CameraItem{detail::word_range(in, b), ast::CameraItemKind::Perspective, nullptr});
  }
};

template <>
struct action<camera_transform> {
  static void apply0(Builder& b) { b.camera.items.emplace_back(std::move(b.pending_transform)); }
};

template <>
struct action<camera> {
  static void apply0(Builder& b) {
    b.camera.range.end = b.last_close_end;
    b.scene.statements.emplace_back(std::move(b.camera));
  }
};

template <>
struct action<kw_light_source_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.light = ast::LightSource{b.range(in), nullptr, std::nullopt, {}};
  }
};

template <>
struct action<light_location> {
  static void apply0(Builder& b) { b.light.location = b.pop(); }
};

template <>
struct action<light_color> {
  static void apply0(Builder& b) { b.light.color = std::move(b.pending_color); }
};

template <>
struct action<light_transform> {
  static void apply0(Builder& b) { b.light.transforms.push_back(std::move(b.pending_transform)); }
};

template <>
struct action<light_source> {
  static void apply0(Builder& b) {
    b.light.range.end = b.last_close_end;
    b.scene.statements.emplace_back(std::move(b.light));
  }
};

template <>
struct action<kw_global_settings_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.global = ast::GlobalSettings{};
    b.global.range = b.range(in);
  }
};

template <typename Kw, ast::Optional<ast::Item> ast::GlobalSettings::*Field, typename Value>
struct action<global_item<Kw, Field, Value>> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::ExprPtr value = detail::take_value<Value>(b);
    const SourceRange r{b.file, b.offset(in.begin()), value->range.end};
    b.global.*Field = ast::Item{r, std::move(value)};
  }
};

template <>
struct action<global_settings> {
  static void apply0(Builder& b) {
    b.global.range.end = b.last_close_end;
    b.scene.statements.emplace_back(std::move(b.global));
  }
};

template <>
struct action<kw_background_word> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.background = ast::Background{b.range(in), {}};
  }
};

template <>
struct action<background_color> {
  static void apply0(Builder& b) { b.background.color = std::move(b.pending_color); }
};

template <>
struct action<background> {
  static void apply0(Builder& b) {
    b.background.range.end = b.last_close_end;
    b.scene.statements.emplace_back(std::move(b.background));
  }
};

template <>
struct action<declare_keyword> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.declare = ast::Declare{};
    b.declare.range = detail::word_range(in, b);
    b.declare.local = *in.begin() == 'l';
  }
};

template <>
struct action<declare_name> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.declare.name = detail::ident(in, b);
  }
};

template <>
struct action<declared_pigment> {
  static void apply0(Builder& b) { b.declare.value = detail::pop_block(b.pigments, b); }
};
template <>
struct action<declared_finish> {
  static void apply0(Builder& b) { b.declare.value = detail::pop_block(b.finishes, b); }
};
template <>
struct action<declared_texture> {
  static void apply0(Builder& b) { b.declare.value = detail::pop_block(b.textures, b); }
};
template <>
struct action<declared_interior> {
  static void apply0(Builder& b) { b.declare.value = detail::pop_block(b.interiors, b); }
};
template <>
struct action<declared_object> {
  static void apply0(Builder& b) { b.declare.value = detail::pop_object(b); }
};
template <>
struct action<declared_expr> {
  static void apply0(Builder& b) { b.declare.value = std::move(b.pending_color.value); }
};

// A directive ends with its value or its ';', not with the white space or comments after it.
template <>
struct action<declare_value> {
  static void apply0(Builder& b) {
    b.directive_end = std::visit(
        [](const auto& v) {
          if constexpr (requires { v->range; }) {
            return v->range.end;
          } else {
            return v.range.end;
          }
        },
        b.declare.value);
  }
};

template <>
struct action<version_value> {
  static void apply0(Builder& b) { b.directive_end = b.exprs.back()->range.end; }
};

template <>
struct action<directive_semicolon> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    b.directive_end = b.offset(in.begin()) + 1;
  }
};

template <>
struct action<declare> {
  static void apply0(Builder& b) {
    b.declare.range.end = b.directive_end;
    b.scene.statements.emplace_back(std::move(b.declare));
  }
};

template <>
struct action<version> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    const SourceRange r{b.file, b.offset(in.begin()), b.directive_end};
    b.scene.statements.emplace_back(ast::Version{r, b.pop()});
  }
};

// A directive's range starts at its '#'.
template <>
struct action<directive> {
  template <typename Input>
  static void apply(const Input& in, Builder& b) {
    ast::Statement& st = b.scene.statements.back();
    if (auto* d = std::get_if<ast::Declare>(&st)) d->range.begin = b.offset(in.begin());
    if (auto* v = std::get_if<ast::Version>(&st)) v->range.begin = b.offset(in.begin());
  }
};

}  // namespace povc::grammar
