#include "grammar/fast_expr.h"

#include "grammar/actions.h"

namespace povc::grammar {

namespace {

// A scalar's node: its number, under a Unary if signed (as number_text's and signed_unary's
// actions make them).
ast::ExprPtr scalar_node(Builder& b, const fast::Scalar& s) {
  const SourceRange r{b.file, b.offset(s.begin), b.offset(s.end)};
  auto number = std::make_unique<ast::Expr>(
      ast::Expr{r, ast::Number{detail::parse_number(std::string_view(s.begin, s.end), r, b)}});
  if (!s.sign) return number;
  const SourceRange u{b.file, b.offset(s.sign), r.end};
  return std::make_unique<ast::Expr>(ast::Expr{u, ast::Unary{*s.sign, std::move(number)}});
}

}  // namespace

void fast_expr::build(Builder& b, const fast::Scalar* parts, int n, const char* start, const char* open,
                      const char* close, const char* form_end) {
  ast::ExprPtr e;
  uint32_t height = 0;
  if (!close) {
    e = scalar_node(b, parts[0]);
    height = parts[0].sign ? 2 : 1;
  } else {
    // vector_close's node: the components' height plus one.
    ast::VectorLiteral v;
    v.components.reserve(static_cast<size_t>(n));
    height = 2;
    for (int k = 0; k < n; ++k) {
      v.components.push_back(scalar_node(b, parts[k]));
      if (parts[k].sign) height = 3;
    }
    e = std::make_unique<ast::Expr>(ast::Expr{{b.file, b.offset(open), b.offset(close) + 1}, std::move(v)});
  }
  if (form_end) {
    // color_literal's node: from the form's word to the operand's end, one level higher.
    const auto form = static_cast<ast::ColorForm>(
        fast::color_form(std::string_view(start, static_cast<size_t>(form_end - start))));
    const SourceRange word{b.file, b.offset(start), b.offset(form_end)};
    const SourceRange r{b.file, word.begin, e->range.end};
    e = std::make_unique<ast::Expr>(ast::Expr{r, ast::ColorLiteral{form, word, std::move(e)}});
    ++height;
  }
  b.exprs.push_back(std::move(e));
  b.heights.push_back(height);
}

}  // namespace povc::grammar
