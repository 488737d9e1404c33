// `povc --dump-ast`: a file's syntax tree as the grammar built it (ast/token.h), as an indented
// tree with line:col positions, or as JSON. Blocks and directive bodies nest; the tokens
// between them are shown as written. Stable output: the grammar tests compare it.
#pragma once

#include <string>

#include "ast/token.h"

namespace povc::ast {

std::string print_text(const TokenFile& file);
std::string print_json(const TokenFile& file);

}  // namespace povc::ast
