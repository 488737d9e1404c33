// Hand-built AST expressions for the lower/ unit tests (which test the passes without the
// parser): one set of builders instead of a copy in each test file.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

#include "ast/expr.h"

namespace povc::test_ast {

inline SourceRange at(uint32_t begin, uint32_t end) { return {0, begin, end}; }
inline ast::ExprPtr make(ast::Expr e) { return std::make_unique<ast::Expr>(std::move(e)); }
inline ast::ExprPtr num(double v, SourceRange r = {}) { return make({r, ast::Number{v}}); }
// `n` is kept as a view: pass a literal (or a string that outlives the node), as the parser
// passes views into the SourceFile.
inline ast::ExprPtr name(std::string_view n, SourceRange r = {}) { return make({r, ast::Name{n}}); }
// <a, b, ...> of plain numbers.
template <class... A>
ast::ExprPtr vec(A... comps) {
  ast::VectorLiteral v;
  (v.components.push_back(num(comps)), ...);
  return make({{}, std::move(v)});
}

}  // namespace povc::test_ast
