// `povc --dump-ast`: the AST as an indented tree with line:col positions, or as JSON. Stable
// output: the grammar tests compare it.
#pragma once

#include <string>

#include "ast/scene.h"
#include "ast/source.h"

namespace povc::ast {

std::string print_text(const Scene& scene, const SourceFile& file);
std::string print_json(const Scene& scene, const SourceFile& file);

}  // namespace povc::ast
