// The parse state the grammar's actions build the AST in: stacks of expressions and of the
// blocks being read, plus the open brackets for "opened here" notes.
#pragma once

#include <string>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/scene.h"

namespace povc::grammar {

// Nesting deeper than this (parentheses, vectors, unary signs, objects in objects) is an error
// rather than a stack overflow.
inline constexpr int kMaxNesting = 256;

struct OpenBracket {
  uint32_t offset;
  char bracket;         // '{', '(', '<'
  const char* context;  // "sphere", "finish", ... for '{'
};

// Where an expression list began: a vector literal or a function call.
struct ListMark {
  size_t stack_size;
  uint32_t begin;
  std::string function;  // for calls
  SourceRange function_range;
};

struct Builder {
  Builder(Diagnostics& d, uint32_t file_id, const char* text_begin)
      : diags(d), file(file_id), base(text_begin) {}

  Diagnostics& diags;
  uint32_t file;
  const char* base;
  ast::Scene scene;
  int depth = 0;

  std::vector<ast::ExprPtr> exprs;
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
    ast::ExprPtr e = std::move(exprs.back());
    exprs.pop_back();
    return e;
  }
  template <typename Node>
  void push(SourceRange r, Node node) {
    exprs.push_back(std::make_unique<ast::Expr>(ast::Expr{r, std::move(node)}));
  }
  // The range from `begin` to the end of the last expression read.
  SourceRange until_last_expr(uint32_t begin) const { return {file, begin, exprs.back()->range.end}; }
};

}  // namespace povc::grammar
