// Turns a SyntaxError into a diagnostic in the language's words: the offending token, what was
// expected there, the nearest keyword, and where an unclosed bracket was opened.
#pragma once

#include <vector>

#include "ast/diagnostics.h"
#include "grammar/builder.h"
#include "grammar/syntax_error.h"

namespace povc::grammar {

void report_syntax_error(const SyntaxError& error, const std::vector<OpenBracket>& open,
                         const SourceFile& file, uint32_t file_id, Diagnostics& diags);

}  // namespace povc::grammar
