#include "grammar/runs.h"

#include <cctype>
#include <cstring>

#include "grammar/actions.h"
#include "grammar/errors.h"
#include "grammar/report.h"

namespace povc::grammar {

namespace {

// must_if's idea with our own exception: a rule with a table entry raises when it fails.
template <typename Rule>
struct control : pegtl::normal<Rule> {
  template <typename ParseInput, typename... States>
  static void failure(const ParseInput& in, States&&... st) {
    if constexpr (error_for<Rule>::value != nullptr) raise(in, st...);
  }

  template <typename ParseInput, typename... States>
  [[noreturn]] static void raise(const ParseInput& in, States&&...) {
    static constexpr ErrorInfo generic{"unexpected text here"};
    const ErrorInfo* info = error_for<Rule>::value != nullptr ? error_for<Rule>::value : &generic;
    throw SyntaxError{in.current(), info};
  }
};

// The white space of the grammar (and of std::isspace in the C locale), without a call per byte.
bool is_blank(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// Skips white space and comments from p; stops at the first other byte (or an unterminated
// comment, which the grammar reports).
const char* skip_blank(const char* p, const char* end) {
  while (p < end) {
    if (is_blank(*p)) {
      ++p;
    } else if (p + 1 < end && p[0] == '/' && p[1] == '/') {
      while (p < end && *p != '\n') ++p;
    } else if (p + 1 < end && p[0] == '/' && p[1] == '*') {
      p = block_comment_end(p, end);
      if (!p) return end;
    } else {
      break;
    }
  }
  return p;
}

// The bytes the cut scan stops at: braces, strings and comments; everything else is passed over
// a table look-up at a time (the scan goes over every byte of a streamed scene, under a lock).
struct StopBytes {
  bool stop[256] = {};
  constexpr StopBytes() {
    stop[static_cast<unsigned char>('{')] = true;
    stop[static_cast<unsigned char>('}')] = true;
    stop[static_cast<unsigned char>('"')] = true;
    stop[static_cast<unsigned char>('/')] = true;
  }
};
constexpr StopBytes kStop;

}  // namespace

const char* run_end(const char* from, const char* target, const char* end) {
  const char* p = from;
  size_t depth = 0;
  while (p < end) {
    if (!kStop.stop[static_cast<unsigned char>(*p)]) {
      ++p;
      continue;
    }
    const char c = *p;
    if (c == '/') {
      const char* q = skip_blank(p, end);  // a comment, or a lone '/'
      p = q > p ? q : p + 1;
    } else if (c == '"') {
      p = static_cast<const char*>(std::memchr(p + 1, '"', static_cast<size_t>(end - p - 1)));
      if (!p) return nullptr;
      ++p;
    } else if (c == '{') {
      ++depth;
      ++p;
    } else {  // '}'
      if (depth == 0) return nullptr;
      ++p;
      if (--depth == 0 && p >= target) {
        const char* q = skip_blank(p, end);
        return q < end && *q == ';' ? q + 1 : p;
      }
    }
  }
  return end;
}

void parse_run(const char* begin, const char* end, const std::string& path, ParsedRun& run) {
  // Growing a vector of large statements by doubling copies them again and again; a scene has
  // roughly one statement per 100 bytes at most.
  run.builder.scene.statements.reserve(static_cast<size_t>(end - begin) / 100 + 16);
  pegtl::memory_input<pegtl::tracking_mode::lazy> in(begin, end, path);
  try {
    pegtl::parse<scene, action, control>(in, run.builder);
  } catch (const SyntaxError& e) {
    run.error = e;
  }
}

bool report_run(std::vector<Diagnostic>& reported, const std::optional<SyntaxError>& error,
                const std::vector<OpenBracket>& open, const SourceFile& file, uint32_t file_id,
                Diagnostics& diags) {
  bool ok = true;
  for (Diagnostic& d : reported) {
    diags.error(d.range, std::move(d.message)).help = std::move(d.help);
    ok = false;
  }
  if (error) {
    SyntaxError e = *error;
    e.offset = static_cast<uint32_t>(e.at - file.text().data());
    report_syntax_error(e, open, file, file_id, diags);
    ok = false;
  }
  return ok;
}

}  // namespace povc::grammar
