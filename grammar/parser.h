// The front end's entry points: read a scene file, and parse its text into the AST.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/scene.h"

namespace povc::grammar {

// Reads a scene file. A missing file, a directory or an unreadable file gets an error in diags
// and a null result.
std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags);

// Parses a scene. Registers the file with diags; on a syntax error (or a bad number) reports it
// and returns nothing. A large file is parsed on up to `threads` threads (0: one per core), in
// runs of whole statements; the result and the diagnostics are the same for any count.
std::optional<ast::Scene> parse(std::shared_ptr<const SourceFile> file, Diagnostics& diags,
                                unsigned threads = 0);

namespace detail {
// Where parse() may cut the text into `parts` runs of whole statements (for tests).
std::vector<const char*> split_points(const std::string& text, size_t parts);
}  // namespace detail

}  // namespace povc::grammar
