// The parse state the grammar's actions build the AST in: stacks of expressions and of the
// blocks being read, plus the open brackets for "opened here" notes.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "grammar/syntax_error.h"

namespace povc::grammar {

// Nesting deeper than this (parentheses, vectors, unary signs, objects in objects) is an error
// rather than a stack overflow.
inline constexpr int kMaxNesting = 256;
// An expression tree taller than this is an error: a chain of 200,000 '+' is parsed in a
// loop, but every later stage (printers, lower/, destructors) may walk the tree recursively.
inline constexpr uint32_t kMaxExprHeight = 1000;
inline constexpr ErrorInfo kExprTooTall{
    "this expression is nested too deeply (more than 1000 levels of operators, brackets or calls)",
    nullptr,
    {},
    "split it into parts with #declare"};

struct OpenBracket {
  uint32_t offset;
  char bracket;         // '{', '(', '<'
  const char* context;  // "sphere", "finish", ... for '{'
};

// Where an expression list began: a vector literal or a function call.
struct ListMark {
  size_t stack_size;
  uint32_t begin;
  std::string_view function;  // for calls: an entry of the static function table
};

struct Builder {
  Builder(uint32_t file_id, const char* text_begin) : file(file_id), base(text_begin) {}

  // Errors that do not stop the parse (a number out of range), for the parser to report in
  // file order.
  std::vector<Diagnostic> reported;
  uint32_t file;
  const char* base;
  ast::Scene scene;
  int depth = 0;
  // Whether simple expressions take the quick reader (fast_expr.h); off only in the tests that
  // check it against the full grammar.
  bool quick_exprs = true;

  std::vector<ast::ExprPtr> exprs;
  std::vector<uint32_t> heights;  // the tree height of each expression in `exprs`
  std::vector<ListMark> lists;
  std::vector<OpenBracket> open;
  uint32_t last_close_end = 0;  // just past the last '}' read
  uint32_t directive_end = 0;   // just past a #declare's or #version's value or its ';'

  // Blocks being read, innermost last.
  std::vector<ast::ObjectPtr> objects;
  std::vector<ast::Pigment> pigments;
  std::vector<ast::Finish> finishes;
  std::vector<ast::Texture> textures;
  std::vector<ast::Interior> interiors;
  ast::Camera camera;
  ast::LightSource light;
  ast::GlobalSettings global;
  ast::Background background;
  ast::Declare declare;
  // An item just read, waiting for its container's action to take it.
  ast::PigmentColor pending_color;
  ast::Transform pending_transform;
  ast::ExprPtr pending_amount;  // `metallic`'s optional amount

  template <typename Input>
  SourceRange range(const Input& in) const {
    return {file, offset(in.begin()), offset(in.end())};
  }
  uint32_t offset(const char* p) const { return static_cast<uint32_t>(p - base); }

  ast::ExprPtr pop() {
    heights.pop_back();
    ast::ExprPtr e = std::move(exprs.back());
    exprs.pop_back();
    return e;
  }
  // Pops an operand of the node about to be pushed, raising `height` to stand above it.
  ast::ExprPtr pop_operand(uint32_t& height) {
    height = std::max(height, heights.back() + 1);
    return pop();
  }
  // Moves the expressions from `from` on into `out` (a vector's components, a call's
  // arguments) and returns the height of a node above them.
  uint32_t take_list(size_t from, ast::List<ast::ExprPtr>& out) {
    uint32_t height = 1;
    for (size_t i = from; i < exprs.size(); ++i) {
      out.push_back(std::move(exprs[i]));
      height = std::max(height, heights[i] + 1);
    }
    exprs.resize(from);
    heights.resize(from);
    return height;
  }
  template <typename Node>
  void push(SourceRange r, Node node, uint32_t height = 1) {
    if (height > kMaxExprHeight) throw SyntaxError{base + r.begin, &kExprTooTall};
    exprs.push_back(std::make_unique<ast::Expr>(ast::Expr{r, std::move(node)}));
    heights.push_back(height);
  }
};

}  // namespace povc::grammar
