// The one exception the grammar throws: where the parse stopped and which table entry says why.
#pragma once

#include <cstdint>

#include "grammar/error_info.h"

namespace povc::grammar {

struct SyntaxError {
  uint32_t offset = 0;
  const ErrorInfo* info = nullptr;
};

}  // namespace povc::grammar
