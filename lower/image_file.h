// The image files a scene may name (height_field, image_map, image_pattern, bump_map): their
// type keywords, the type a file's extension implies, and which ones povc reads.
#pragma once

#include <string>
#include <string_view>

#include "trace/image_read.h"

namespace povc::lower {

struct ImageType {
  std::string_view word;
  bool readable;
  trace::ImageFileKind kind;
};

// The type a keyword names (png, jpeg, gif, ...), or null.
const ImageType* image_type_named(std::string_view word);
// POV-Ray's type for a file named without a type keyword, from its extension; null if none.
const ImageType* image_type_of_file(const std::string& name);

}  // namespace povc::lower
