// The one exception the grammar throws: where the parse stopped and which table entry says why.
#pragma once

#include <cstdint>

#include "grammar/error_info.h"

namespace povc::grammar {

// `at` points into the scene text (chunks of one file may be parsed apart, so an offset
// relative to a chunk would be ambiguous); the parser turns it into a file offset.
struct SyntaxError {
  const char* at = nullptr;
  const ErrorInfo* info = nullptr;
  uint32_t offset = 0;  // filled in by the parser from `at`
};

}  // namespace povc::grammar
