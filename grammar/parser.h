// The front end's entry points: read a scene file, and parse its text into the AST.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "ast/diagnostics.h"
#include "ast/scene.h"

namespace povc::grammar {

// Reads a scene file. A missing file, a directory or an unreadable file gets an error in diags
// and a null result.
std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags);

// Parses a scene. Registers the file with diags; on a syntax error (or a bad number) reports it
// and returns nothing.
std::optional<ast::Scene> parse(std::shared_ptr<const SourceFile> file, Diagnostics& diags);

}  // namespace povc::grammar
