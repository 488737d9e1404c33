// trace/: renders a render-IR scene into an image, tile by tile on all cores.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "trace/ir.h"
#include "trace/uninitialised.h"

namespace povc::trace {

// Linear colours, row-major, top row first. Stored as float: ample for 16-bit output, and half
// the memory of double (a 1024x1024 image is 12 MB, not 25).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3, UninitialisedAllocator<glm::vec3>> pixels;
};

struct RenderOptions {
  int width = 512;
  int height = 512;
  int threads = 0;        // 0: all cores
  bool progress = false;  // a progress line on stderr
  // Called on the calling thread with each band of finished rows, top to bottom, while the
  // rest is still being rendered (every row once, all of them before render() returns): an
  // image file can be written as the image is made.
  std::function<void(const Image& image, int first_row, int row_count)> on_rows;
};

struct RenderStats {
  double build_seconds = 0;
  double render_seconds = 0;
  uint64_t camera_rays = 0;
  uint64_t reflected_rays = 0;
  uint64_t refracted_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t box_tests = 0;
  uint64_t object_tests = 0;
};

Image render(const ir::Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

}  // namespace povc::trace
