// The structure pass: after lexing, each bracket is linked to its partner and each structural
// directive to its next clause, its #end and back (ast/token.h says which link is which).
#pragma once

#include "ast/diagnostics.h"
#include "ast/token.h"

namespace povc::grammar {

// Links `file`'s tokens. A bracket is linked only to a partner in the same directive body (a
// brace opened in one #if branch and closed after the #end is left unlinked: only the reader,
// which runs the directives, can pair it). Reports the directives that do not nest (an #end
// with nothing to end, an #else outside an #if or #switch, an #if never ended) and returns
// false if there was one.
bool link_structure(ast::TokenFile& file, Diagnostics& diags);

}  // namespace povc::grammar
