// An entry of the error-message table: what the language expected at a point of the grammar.
#pragma once

#include <span>
#include <string_view>

namespace povc::grammar {

struct ErrorInfo {
  // What was expected, in the language's words. May hold one "{}" for `context`.
  const char* message = nullptr;
  // The construct being read ("sphere", "finish", ...): names the block in "unknown keyword 'x'
  // in sphere" and in "opened here" notes. Null at top level.
  const char* context = nullptr;
  // The keywords allowed at this point, for "did you mean" and "not allowed here".
  std::span<const std::string_view> keywords = {};
  // An extra hint printed as "= help: ...", or null.
  const char* help = nullptr;
  // True where a closing bracket was expected: the note then points at the opening one.
  bool closes = false;
};

}  // namespace povc::grammar
