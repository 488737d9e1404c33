// The heights of a height_field's image, as POV-Ray 3.7 derives them (image_height_at): a
// palette image gives its index times 256, a grey image its grey level times 65535, an 8-bit
// colour image red as the high byte and green as the low one, a 16-bit colour image its grey
// (0.297 red + 0.589 green + 0.114 blue) times 65535.
#pragma once

#include <string>

#include "trace/shape/height_field.h"

namespace povc::trace {

enum class HeightImageKind { Png, Pgm, Ppm, Tga };

// Reads the file; false with `problem` set ("not a PNG file", ...) if it cannot.
bool read_height_image(const std::string& path, HeightImageKind kind, HeightGrid& grid, std::string& problem);

}  // namespace povc::trace
