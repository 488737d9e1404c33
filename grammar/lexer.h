// The grammar's entry points: a file's text into its tokens and their structure (ast/token.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string_view>

#include "ast/diagnostics.h"
#include "ast/token.h"

namespace povc::grammar {

// Directives nested deeper than this (#if in #if ...) are an error rather than a deep stack.
inline constexpr size_t kMaxDirectiveNesting = 256;
// Brackets nested deeper than this are an error: every later stage may recurse over them.
inline constexpr size_t kMaxBracketNesting = 256;

// Lexes the text [begin, end) of `source` (a whole file, or one run of whole statements of it)
// and links its brackets and directives. Reports every lexical and structural error it finds
// (a malformed number, an unterminated string or comment, a stray byte, an #end without its
// #if, an #if without its #end, an unknown directive) and returns nothing if there was one.
// A UTF-8 byte-order mark at the start of the file is skipped, as POV-Ray does.
std::shared_ptr<const ast::TokenFile> lex(std::shared_ptr<const SourceFile> source, uint32_t file_id,
                                          const char* begin, const char* end, Diagnostics& diags);

// The whole file.
std::shared_ptr<const ast::TokenFile> lex_file(std::shared_ptr<const SourceFile> source, uint32_t file_id,
                                               Diagnostics& diags);

}  // namespace povc::grammar

namespace povc::grammar {

struct StreamOptions {
  unsigned threads = 1;  // lexing threads, at most 8
  // About how much text a run holds: the runs ahead of the reader are held in memory.
  size_t run_bytes = size_t{128} << 10;
  // Where the threads come from: run_on_threads(n, task) calls task(0) .. task(n - 1) at once,
  // task(0) on the calling thread, and returns when all have returned (trace::Workers::run).
  // Unset, the stream starts its threads itself.
  std::function<void(int n, const std::function<void(int)>& task)> run_on_threads;
};

// Lexes a large file in runs of whole top-level statements, side by side on the stream's
// threads, and hands each run's tokens to `consume` in file order, one run at a time (from
// whichever thread finds the next one due). The diagnostics are lex_file()'s, in file order. A
// run with an error stops the stream; `consume` returning false stops it too. Returns false if
// a run had an error.
bool lex_streamed(std::shared_ptr<const SourceFile> source, uint32_t file_id, Diagnostics& diags,
                  const std::function<bool(std::shared_ptr<const ast::TokenFile>)>& consume,
                  const StreamOptions& options = {});

namespace detail {
// The end of the run that starts at `from` and reaches at least `target`: just after the first
// '}' at or past `target` that closes a top-level block outside any directive's body or
// parentheses (and the ';' that may follow it), unless a layered texture's next `texture` goes
// on after it. `end` when there is no such '}'; null when the text does not balance before it
// (the rest is then lexed in one piece, which reports the error properly).
const char* run_end(const char* from, const char* target, const char* end);
// The end of the block comment opening at `p` ("/*"), or null if it is never closed. Comments
// nest (POV-Ray allows `/* /* */ */`); scanned in a loop, so deep nesting cannot exhaust the
// stack. `nested` tells whether a "/*" was inside.
const char* block_comment_end(const char* p, const char* end, bool& nested);
}  // namespace detail

}  // namespace povc::grammar
