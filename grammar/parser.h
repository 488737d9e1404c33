// Reading a scene file into memory.
#pragma once

#include <memory>
#include <string>

#include "ast/diagnostics.h"
#include "ast/source.h"

namespace povc::grammar {

// Reads a scene file ("-": the standard input) to its end, whatever size it reports (pipes,
// /proc). A missing file, a directory or an unreadable file gets an error in diags and a null
// result.
std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags);

}  // namespace povc::grammar
