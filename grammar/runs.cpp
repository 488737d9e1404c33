#include "grammar/runs.h"

#include <emmintrin.h>  // SSE2, part of every x86-64

#include <cctype>
#include <cstring>

#include "grammar/actions.h"
#include "grammar/errors.h"
#include "grammar/report.h"

namespace povc::grammar {

namespace {

// Whether the error table has an entry for Rule. Asked of the entry's presence, not of its
// address compared with null: GCC does not take that as a constant under -fsanitize=undefined.
template <typename Rule>
constexpr bool has_error_entry = requires {
  error_for<Rule>::info;
};

// must_if's idea with our own exception: a rule with a table entry raises when it fails.
template <typename Rule>
struct control : pegtl::normal<Rule> {
  template <typename ParseInput, typename... States>
  static void failure(const ParseInput& in, States&&... st) {
    if constexpr (has_error_entry<Rule>) raise(in, st...);
  }

  template <typename ParseInput, typename... States>
  [[noreturn]] static void raise(const ParseInput& in, States&&...) {
    static constexpr ErrorInfo generic{"unexpected text here"};
    if constexpr (has_error_entry<Rule>)
      throw SyntaxError{in.current(), &error_for<Rule>::info};
    else
      throw SyntaxError{in.current(), &generic};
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

// The first byte at or after p that the cut scan must look at (a brace, a quote or a slash),
// or end. The scan goes over every byte of a streamed scene, under a lock: 16 bytes a step.
const char* next_stop(const char* p, const char* end) {
  const __m128i open = _mm_set1_epi8('{'), close = _mm_set1_epi8('}'), quote = _mm_set1_epi8('"'),
                slash = _mm_set1_epi8('/');
  for (; end - p >= 16; p += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i hit = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, open), _mm_cmpeq_epi8(v, close)),
                                     _mm_or_si128(_mm_cmpeq_epi8(v, quote), _mm_cmpeq_epi8(v, slash)));
    if (const int bits = _mm_movemask_epi8(hit)) return p + __builtin_ctz(static_cast<unsigned>(bits));
  }
  for (; p < end; ++p)
    if (*p == '{' || *p == '}' || *p == '"' || *p == '/') return p;
  return end;
}

}  // namespace

const char* run_end(const char* from, const char* target, const char* end) {
  const char* p = from;
  size_t depth = 0;
  for (;;) {
    p = next_stop(p, end);
    if (p == end) break;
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
