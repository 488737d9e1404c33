// Writes an image as PNG (8 or 16 bits) or, for a name ending in .ppm, as binary PPM. The file is
// written under a temporary name and renamed, so a failed run never leaves a partial image.
#pragma once

#include <string>

#include "trace/render.h"

namespace povc::trace {

// Returns an empty string on success, else a message saying what went wrong.
std::string write_image(const Image& image, const std::string& path, int bit_depth = 8);

}  // namespace povc::trace
