// A scene's text as runs of whole top-level statements: where the text may be cut, one run
// parsed on its own, and its errors reported. The grammar is context-free, so a run parses
// alone exactly as it would in one pass over the file: parse() parses the runs side by side,
// parse_streamed() hands them on one after another.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ast/diagnostics.h"
#include "grammar/builder.h"
#include "grammar/syntax_error.h"

namespace povc::grammar {

// The end of the run that starts at `from` (the start of the text, or the end of an earlier
// run) and reaches at least `target`: just after the first '}' at or past `target` that closes
// a top-level block (and the ';' that may follow it). `end` when no such '}' comes. Null when
// the braces do not balance or a string is not closed before that '}': the rest of the text is
// then parsed in one piece, which reports the error properly. One scan that skips comments and
// strings.
const char* run_end(const char* from, const char* target, const char* end);

struct ParsedRun {
  explicit ParsedRun(Builder b) : builder(std::move(b)) {}
  Builder builder;  // the run's statements are builder.scene.statements
  std::optional<SyntaxError> error;
};

// Parses the text [begin, end) of `path`, a run of whole statements, into `run`.
void parse_run(const char* begin, const char* end, const std::string& path, ParsedRun& run);

// Reports a run's errors as a one-pass parse does: its bad numbers, then its syntax error,
// whose message may point at the brackets `open` when it stopped. False if there was any.
bool report_run(std::vector<Diagnostic>& reported, const std::optional<SyntaxError>& error,
                const std::vector<OpenBracket>& open, const SourceFile& file, uint32_t file_id,
                Diagnostics& diags);

}  // namespace povc::grammar
