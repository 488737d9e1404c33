// trace/: renders a render-IR scene into an image, tile by tile on all cores.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "trace/ir.h"
#include "trace/uninitialised.h"

namespace povc::trace {

class Workers;

// Linear colours, row-major, top row first. Stored as float: ample for 16-bit output, and half
// the memory of double (a 1024x1024 image is 12 MB, not 25).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3, UninitialisedAllocator<glm::vec3>> pixels;
};

// Finished rows of an image: rows [first, first + count), `width` pixels each, row-major.
struct Rows {
  int width = 0;
  int first = 0;
  int count = 0;
  const glm::vec3* pixels = nullptr;  // row `first`'s first pixel
};

inline Rows rows_of(const Image& image, int first, int count) {
  return {image.width, first, count, image.pixels.data() + static_cast<size_t>(first) * image.width};
}

struct RenderOptions {
  int width = 512;
  int height = 512;
  int threads = 0;        // 0: all cores
  bool progress = false;  // a progress line on stderr, redrawn as rays are traced
  // Once set (by a signal handler, say), every ray is black and no tile starts: the render ends
  // within moments, incomplete, and render_rows() returns false.
  const std::atomic<bool>* stop = nullptr;
  // Told, once, when the ray tree grows so fast that the image would take hours at the rate
  // seen (at a high max_depth, reflective and transparent surfaces double it at each level).
  std::function<void(const std::string&)> warn = nullptr;
  // POV-Ray 3.7's antialiasing method 1 (+A, +R, -J): a pixel whose colour differs from its left
  // or upper neighbour's by at least `antialias` (summed over r, g, b after gamma 1/aa_gamma) is
  // supersampled on an aa_depth x aa_depth grid; negative: off.
  double antialias = -1;
  int aa_depth = 3;
  double aa_gamma = 2.5;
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

// Renders the image band by band and hands each band of finished rows to on_rows, top to
// bottom, one call at a time (from whichever render thread finished the band: the calling
// thread is one), while the rest is still being rendered (every row once, all of them before
// render_rows() returns). Only the bands in flight are held: an image file is
// written as it is made, and the whole image never takes memory. Returns false if
// options.stop ended it first (then not every row was handed on).
bool render_rows(const ir::Scene& scene, const RenderOptions& options,
                 const std::function<void(const Rows&)>& on_rows, RenderStats* stats = nullptr);
// The same on the threads of `workers` (options.threads is not looked at), which build the
// scene's BVH and render it: a program that keeps its threads from stage to stage (povc).
bool render_rows(const ir::Scene& scene, const RenderOptions& options, Workers& workers,
                 const std::function<void(const Rows&)>& on_rows, RenderStats* stats = nullptr);

// The whole image.
Image render(const ir::Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

}  // namespace povc::trace
