// The AST printers' common shape: one walk over the tree (walk.cpp) drives an emitter, so the
// text and JSON forms cannot drift apart.
#pragma once

#include <string>
#include <string_view>

#include "ast/scene.h"
#include "ast/source.h"

namespace povc::ast {

class TreeWriter {
 public:
  virtual ~TreeWriter() = default;
  // A node starts; `label` names the parent's field it fills (empty inside a list).
  virtual void open(std::string_view label, std::string_view kind, SourceRange range) = 0;
  virtual void attr(std::string_view key, std::string_view value) = 0;
  virtual void attr(std::string_view key, double value) = 0;
  virtual void attr(std::string_view key, bool value) = 0;
  virtual void list_open(std::string_view label) = 0;
  virtual void list_close() = 0;
  virtual void close() = 0;
};

void walk(const Scene& scene, TreeWriter& out);

}  // namespace povc::ast
