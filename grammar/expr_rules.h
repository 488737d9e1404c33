// Expression rules: float, vector and colour expressions share one grammar (POV-Ray types them
// by context, which lower/ does). Precedence: unary > * / > + -.
#pragma once

#include "grammar/builder.h"
#include "grammar/fast_expr.h"
#include "grammar/lexical.h"

namespace povc::grammar {

// Wraps a rule that may recurse, counting the depth in the Builder, so that 200,000 nested '('
// get a diagnostic instead of overflowing the C++ stack. R starts with the token that opens the
// level (`(`, `<`, a sign, ...), so the diagnostic points at the first one that is too deep.
template <typename R>
struct nested {
  using rule_t = nested;
  using subs_t = pegtl::type_list<R>;
  static const ErrorInfo too_deep;

  template <pegtl::apply_mode A, pegtl::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput>
  static bool match(ParseInput& in, Builder& b) {
    if (b.depth >= kMaxNesting) throw SyntaxError{in.current(), &too_deep};
    ++b.depth;
    struct Guard {
      int& d;
      ~Guard() { --d; }
    } guard{b.depth};
    return pegtl::match<R, A, M, Action, Control>(in, b);
  }
};

template <typename R>
const ErrorInfo nested<R>::too_deep{"nesting is too deep (more than 256 levels)",
                                    nullptr,
                                    {},
                                    "split the expression or the object into declared parts"};

struct expr;
struct unary;

// A word from a fixed list: function names and built-in constants are reserved words.
template <const auto& List>
struct word_in {
  using rule_t = word_in;
  using subs_t = pegtl::type_list<>;

  template <typename ParseInput>
  static bool match(ParseInput& in) {
    const char* p = in.current();
    const char* end = in.end();
    const char* q = p;
    while (q < end && (std::isalnum(static_cast<unsigned char>(*q)) || *q == '_')) ++q;
    const std::string_view w(p, static_cast<size_t>(q - p));
    for (std::string_view k : List) {
      if (k == w) {
        in.bump(w.size());
        return true;
      }
    }
    return false;
  }
};

inline constexpr std::array kFunctions{
    std::string_view("abs"),     std::string_view("sqrt"),  std::string_view("pow"),
    std::string_view("sin"),     std::string_view("cos"),   std::string_view("tan"),
    std::string_view("asin"),    std::string_view("acos"),  std::string_view("atan2"),
    std::string_view("min"),     std::string_view("max"),   std::string_view("radians"),
    std::string_view("degrees"), std::string_view("floor"), std::string_view("ceil"),
    std::string_view("mod"),     std::string_view("exp"),   std::string_view("log")};
inline constexpr std::array kConstants{
    std::string_view("pi"),    std::string_view("x"),   std::string_view("y"),  std::string_view("z"),
    std::string_view("t"),     std::string_view("u"),   std::string_view("v"),  std::string_view("true"),
    std::string_view("false"), std::string_view("yes"), std::string_view("no"), std::string_view("on"),
    std::string_view("off")};

struct number_literal : number {};
struct name_ref : identifier {};
struct constant_word : word_in<kConstants> {};
struct constant : padded<constant_word> {};

// ( e )
struct paren_open : punct<'('> {};
struct paren_inner : pegtl::seq<expr> {};
struct paren_close : punct<')'> {};
struct paren_expr
    : pegtl::seq<pegtl::at<pegtl::one<'('>>, nested<pegtl::seq<paren_open, paren_inner>>, paren_close> {};

// < e, e, ... >
struct angle_open : punct<'<'> {};
struct vector_component : pegtl::seq<expr> {};
struct vector_close : punct<'>'> {};
struct vector_literal
    : pegtl::seq<pegtl::at<pegtl::one<'<'>>,
                 nested<pegtl::seq<angle_open, vector_component, pegtl::star<comma, vector_component>>>,
                 vector_close> {};

// f(e, ...)
struct function_word : word_in<kFunctions> {};
struct function_name : padded<function_word> {};
struct call_open : punct<'('> {};
struct call_argument : pegtl::seq<expr> {};
struct call_close : punct<')'> {};
struct call
    : pegtl::seq<
          pegtl::at<function_name>,
          nested<pegtl::seq<function_name, call_open, call_argument, pegtl::star<comma, call_argument>>>,
          call_close> {};
// `foo(...)` with a name that is not a function: reported as an unknown function (errors.h), with
// the nearest one, rather than as a stray '('.
struct unknown_function : pegtl::failure {};
struct unknown_call : pegtl::seq<pegtl::at<identifier, pegtl::one<'('>>, unknown_function> {};

// rgb e, rgbf e, rgbt e, rgbft e
POVC_KW(kw_rgb, "rgb");
POVC_KW(kw_rgbf, "rgbf");
POVC_KW(kw_rgbt, "rgbt");
POVC_KW(kw_rgbft, "rgbft");
struct color_form : pegtl::sor<kw_rgbft, kw_rgbf, kw_rgbt, kw_rgb> {};
// Kw gives the message its word.
template <typename Kw>
struct color_operand : pegtl::seq<expr> {};
template <typename Kw>
struct color_form_with : pegtl::seq<Kw, color_operand<Kw>> {};
struct color_literal : pegtl::seq<pegtl::at<color_form>,
                                  nested<pegtl::sor<color_form_with<kw_rgbft>, color_form_with<kw_rgbf>,
                                                    color_form_with<kw_rgbt>, color_form_with<kw_rgb>>>> {};

struct primary : pegtl::sor<number_literal, bad_number, paren_expr, vector_literal, call, color_literal,
                            constant, unknown_call, name_ref> {};

// e.x, e.red, ...
struct member_text : pegtl::seq<pegtl::one<'.'>, pegtl::identifier> {};
struct member : padded<member_text> {};
struct postfix : pegtl::seq<primary, pegtl::star<member>> {};

struct sign : padded<pegtl::one<'-', '+'>> {};
struct signed_operand : pegtl::seq<unary> {};
struct signed_unary : pegtl::seq<pegtl::at<sign>, nested<pegtl::seq<sign, signed_operand>>> {};
struct unary : pegtl::sor<signed_unary, postfix> {};

template <char Op, typename Operand>
struct operand_after : pegtl::seq<Operand> {};
template <char Op, typename Operand>
struct binary_tail : pegtl::seq<punct<Op>, operand_after<Op, Operand>> {};

struct term : pegtl::seq<unary, pegtl::star<pegtl::sor<binary_tail<'*', unary>, binary_tail<'/', unary>>>> {};
struct full_expr : pegtl::seq<term, pegtl::star<pegtl::sor<binary_tail<'+', term>, binary_tail<'-', term>>>> {
};
// A lone number or vector of numbers by the quick reader (fast_expr.h), anything else in full.
struct expr : pegtl::sor<fast_expr, full_expr> {};

// ---- colour positions ------------------------------------------------------------------------
// [color|colour] then an expression, optionally followed by channel items (`White filter 0.5`),
// or channel items alone (`red 1 green 0.5`).

POVC_KW(kw_color, "color");
POVC_KW(kw_colour, "colour");
POVC_KW(kw_red, "red");
POVC_KW(kw_green, "green");
POVC_KW(kw_blue, "blue");
POVC_KW(kw_filter, "filter");
POVC_KW(kw_transmit, "transmit");
struct color_keyword : pegtl::sor<kw_color, kw_colour> {};
struct channel_keyword : pegtl::sor<kw_red, kw_green, kw_blue, kw_filter, kw_transmit> {};

template <typename Kw>
struct channel_value : expr {};
template <typename Kw>
struct channel_with : pegtl::seq<Kw, channel_value<Kw>> {};
struct channel_item : pegtl::sor<channel_with<kw_red>, channel_with<kw_green>, channel_with<kw_blue>,
                                 channel_with<kw_filter>, channel_with<kw_transmit>> {};
struct channels_start : pegtl::success {};  // action: push a ColorChannels with no base
struct channels_wrap : pegtl::success {};   // action: the last expression becomes the base
struct channels_only : pegtl::seq<pegtl::at<channel_keyword>, channels_start, pegtl::plus<channel_item>> {};
struct color_body
    : pegtl::sor<channels_only, pegtl::seq<expr, pegtl::opt<pegtl::at<channel_keyword>, channels_wrap,
                                                            pegtl::plus<channel_item>>>> {};
struct color_after_keyword : color_body {};

// A colour item with its keyword flag; containers derive from color_item and take pending_color.
struct color_with_keyword : pegtl::seq<color_keyword, color_after_keyword> {};
struct color_bare : color_body {};
struct color_item : pegtl::sor<color_with_keyword, color_bare> {};

}  // namespace povc::grammar
