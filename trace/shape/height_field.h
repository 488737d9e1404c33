// height_field { image }: a grid of heights over the unit square, x and z from 0 to 1, y the
// height over 65536 (POV-Ray's 16-bit scale). Each cell is two triangles split along the
// diagonal from (x+1, z) to (x, z+1); `smooth` interpolates POV-Ray's vertex normals;
// `water_level` cuts away what lies below that height.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// The heights of an image, as POV-Ray takes them (0 to 65535), width x depth values with row 0
// the image's top row (which lies at z = 1).
struct HeightGrid {
  int width = 0, depth = 0;  // at least 2 each
  std::vector<uint16_t> heights;
};

// `source` names the image for listings; water_level is a fraction of the full height (0..1).
// `function`, if given, made the grid (`height_field { function W, H { ... } }`): the listings
// write it in the source's place.
ir::ModelRef make_height_field(HeightGrid grid, bool smooth, double water_level, std::string source,
                               std::shared_ptr<const ir::Function> function = nullptr);

}  // namespace povc::trace
