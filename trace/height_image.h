// The heights of a height_field's image, as POV-Ray 3.7 derives them (image_height_at): a
// palette image gives its index times 256, a grey image its grey level times 65535, an 8-bit
// colour image red as the high byte and green as the low one, a 16-bit colour image its grey
// (0.297 red + 0.589 green + 0.114 blue) times 65535.
#pragma once

#include <string>

#include "trace/image_read.h"
#include "trace/shape/height_field.h"

namespace povc::trace {

// The heights of a decoded image; false with `problem` set if it is too small for a field.
bool height_grid_of(const DecodedImage& image, HeightGrid& grid, std::string& problem);

// Reads the file (trace/image_read.h) and makes its heights.
bool read_height_image(const std::string& path, ImageFileKind kind, HeightGrid& grid, std::string& problem);

}  // namespace povc::trace
