// render_rows(): the image is cut into tiles that the threads (the caller and the Workers that
// built the scene) take from a TileQueue, each its own strip of columns band by band; the thread
// that completes a band hands the finished bands on, in order, to the caller's callback (an
// image file being written).
// Pixels depend only on the scene, so the image is the same for any number of threads; each
// thread keeps its own statistics, summed at the end.
#include "trace/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "trace/camera.h"
#include "trace/parallel.h"
#include "trace/progress.h"
#include "trace/tile_queue.h"
#include "trace/tracer.h"
#include "trace/world.h"

namespace povc::trace {
namespace {

constexpr int kTileSize = 32;

// The growth warning: given once the render has run this long, if a pixel takes at least this
// many rays (a depth-5 scene takes tens), or a tenth as many and the image would take at least
// this much longer.
constexpr double kGrowthSeconds = 2;
constexpr double kGrowthRaysPerPixel = 1e6;
constexpr double kGrowthRemainingSeconds = 600;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void add(RenderStats& total, const RenderStats& s) {
  total.camera_rays += s.camera_rays;
  total.reflected_rays += s.reflected_rays;
  total.refracted_rays += s.refracted_rays;
  total.shadow_rays += s.shadow_rays;
  total.box_tests += s.box_tests;
  total.object_tests += s.object_tests;
}

// POV-Ray 3.7's antialiasing method 1 over one tile, which is one of its 32 x 32 render blocks
// (TraceTask::NonAdaptiveSupersamplingM1, jitter off): each pixel is traced at its centre and
// compared with its left and upper neighbours; where they differ by the threshold, the pixels
// not yet supersampled are. The row above the block and the column left of it are traced for
// the comparison only (so a block does not depend on its neighbours, nor the image on the
// threads).
class Antialiaser {
 public:
  Antialiaser(const RenderOptions& o, const CameraRays& camera) : o_(o), camera_(camera) {}

  void tile(Tracer& tracer, int x0, int y0, int x1, int y1, glm::vec3* rows, int width) {
    stride_ = x1 - x0 + 1;
    x0_ = x0;
    y0_ = y0;
    const size_t n = static_cast<size_t>(stride_) * (y1 - y0 + 1);
    colour_.assign(n, Vec3(0.0));
    done_.assign(n, 0);
    for (int i = x0; i < x1; ++i) {
      at(i, y0 - 1) = tracer.camera_ray(camera_.ray(i, y0 - 1));
      flag(i, y0 - 1) = 1;
    }
    for (int j = y0; j < y1; ++j) {
      at(x0 - 1, j) = tracer.camera_ray(camera_.ray(x0 - 1, j));
      flag(x0 - 1, j) = 1;
      for (int i = x0; i < x1; ++i) {
        at(i, j) = tracer.camera_ray(camera_.ray(i, j));
        const Vec3 cur = encode(at(i, j));
        const bool left_diff = distance(encode(at(i - 1, j)), cur) >= o_.antialias;
        const bool top_diff = distance(encode(at(i, j - 1)), cur) >= o_.antialias;
        if (!flag(i - 1, j) && left_diff) supersample(tracer, i - 1, j);
        if (!flag(i, j - 1) && top_diff) supersample(tracer, i, j - 1);
        if (left_diff || top_diff) supersample(tracer, i, j);
      }
    }
    for (int j = y0; j < y1; ++j)
      for (int i = x0; i < x1; ++i) rows[static_cast<size_t>(j - y0) * width + i] = glm::vec3(at(i, j));
  }

 private:
  size_t index(int i, int j) const { return static_cast<size_t>(j - y0_ + 1) * stride_ + (i - x0_ + 1); }
  Vec3& at(int i, int j) { return colour_[index(i, j)]; }
  char& flag(int i, int j) { return done_[index(i, j)]; }
  Vec3 encode(const Vec3& c) const {
    const double g = 1.0 / o_.aa_gamma;
    return {std::pow(std::max(c.x, 0.0), g), std::pow(std::max(c.y, 0.0), g),
            std::pow(std::max(c.z, 0.0), g)};
  }
  static double distance(const Vec3& a, const Vec3& b) {
    return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
  }
  // The centre sample and an aa_depth x aa_depth grid, averaged (SupersampleOnePixel).
  void supersample(Tracer& tracer, int i, int j) {
    flag(i, j) = 1;
    const int d = o_.aa_depth;
    const double step = 1.0 / d;
    const double range = 0.5 - step * 0.5;
    Vec3 sum = at(i, j);
    for (double yy = -range; yy <= range + 1e-10; yy += step)
      for (double xx = -range; xx <= range + 1e-10; xx += step)
        sum += tracer.camera_ray(camera_.ray_at(i + 0.5 + xx, j + 0.5 + yy));
    at(i, j) = sum / static_cast<double>(d * d + 1);
  }

  const RenderOptions& o_;
  const CameraRays& camera_;
  int stride_ = 0, x0_ = 0, y0_ = 0;
  std::vector<Vec3> colour_;  // the tile with a row above and a column to its left
  std::vector<char> done_;    // supersampled, or never to be
};

// The pixels of the bands being rendered. A band's buffer is taken when its first tile starts
// and given back once its rows are handed on; given-back buffers are reused, so the memory
// stays that of the few bands in flight (already faulted in).
class BandBuffers {
 public:
  BandBuffers(int bands, size_t pixels_per_band) : held_(bands), size_(pixels_per_band) {}

  glm::vec3* take(int band) {
    std::lock_guard lock(mutex_);
    std::unique_ptr<glm::vec3[]>& held = held_[band];
    if (!held) {
      if (free_.empty()) {
        held = std::make_unique_for_overwrite<glm::vec3[]>(size_);  // every pixel is written
      } else {
        held = std::move(free_.back());
        free_.pop_back();
      }
    }
    return held.get();
  }
  // Once band `band` has been handed on, its buffer goes back.
  void give_back(int band) {
    std::lock_guard lock(mutex_);
    if (held_[band]) free_.push_back(std::move(held_[band]));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<glm::vec3[]>> held_;  // per band
  std::vector<std::unique_ptr<glm::vec3[]>> free_;
  size_t size_;
};

}  // namespace

bool render_rows(const ir::Scene& scene, const RenderOptions& options,
                 const std::function<void(const Rows&)>& on_rows, RenderStats* stats) {
  Workers workers(options.threads);
  return render_rows(scene, options, workers, on_rows, stats);
}

bool render_rows(const ir::Scene& scene, const RenderOptions& options, Workers& workers,
                 const std::function<void(const Rows&)>& on_rows, RenderStats* stats) {
  const int width = std::max(0, options.width), height = std::max(0, options.height);

  RenderStats total;
  auto start = std::chrono::steady_clock::now();
  // The same threads build the scene and render it.
  const World world(scene, workers);
  total.build_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const CameraRays camera(scene.camera, width, height);
  const int tiles_x = (width + kTileSize - 1) / kTileSize;
  const int tiles_y = (height + kTileSize - 1) / kTileSize;
  const int tile_count = tiles_x * tiles_y;
  const int threads = std::clamp(workers.size(), 1, std::max(1, tile_count));

  BandBuffers buffers(tiles_y, static_cast<size_t>(width) * kTileSize);
  TileQueue queue(tiles_x, tiles_y, threads);
  std::atomic<uint64_t> pixels_done{0};
  // Per band of tile rows, how many of its tiles are finished.
  std::vector<std::atomic<int>> band_tiles(tiles_y);
  std::vector<RenderStats> thread_stats(threads);
  const bool antialias = options.antialias >= 0;
  auto render_tile = [&](Tracer& tracer, int tile, Antialiaser& aa) {
    const int band = tile / tiles_x;
    const int x0 = (tile % tiles_x) * kTileSize, y0 = band * kTileSize;
    const int x1 = std::min(x0 + kTileSize, width), y1 = std::min(y0 + kTileSize, height);
    glm::vec3* rows = buffers.take(band);
    if (antialias) {
      aa.tile(tracer, x0, y0, x1, y1, rows, width);
      pixels_done.fetch_add(static_cast<uint64_t>(x1 - x0) * (y1 - y0), std::memory_order_relaxed);
    } else
      for (int j = y0; j < y1; ++j) {
        for (int i = x0; i < x1; ++i)
          rows[static_cast<size_t>(j - y0) * width + i] = glm::vec3(tracer.camera_ray(camera.ray(i, j)));
        pixels_done.fetch_add(static_cast<uint64_t>(x1 - x0), std::memory_order_relaxed);
      }
    // Release: the band's pixels are visible to whoever sees the count complete.
    return band_tiles[band].fetch_add(1, std::memory_order_release) + 1 == tiles_x;
  };
  auto stopped = [&] { return options.stop && options.stop->load(std::memory_order_relaxed); };

  const uint64_t all = static_cast<uint64_t>(width) * height;
  std::optional<ProgressLine> line;
  if (options.progress) line.emplace(all);
  // The progress line and the growth warning: redrawn, and looked at, as tiles finish and every
  // TraceWatch::kTickRays rays, by whichever thread gets there first (the others go on tracing).
  std::atomic<uint64_t> rays_traced{0};
  std::mutex reporting;
  bool warned = false;
  auto report = [&] {
    if (!line && !options.warn) return;
    std::unique_lock lock(reporting, std::try_to_lock);
    if (!lock) return;
    const uint64_t done = pixels_done.load(std::memory_order_relaxed);
    const uint64_t rays = rays_traced.load(std::memory_order_relaxed);
    if (line) line->update(done, rays);
    const double elapsed = seconds_since(start);
    if (warned || !options.warn || elapsed < kGrowthSeconds || done >= all) return;
    // Each thread has a pixel under way: counting them keeps this a lower bound of the rays a
    // pixel takes, as is the time it gives.
    const double per_pixel = static_cast<double>(rays) / static_cast<double>(done + threads);
    const double remaining =
        per_pixel * static_cast<double>(all - done) / (static_cast<double>(rays) / elapsed);
    if (per_pixel < kGrowthRaysPerPixel &&
        (per_pixel < kGrowthRaysPerPixel / 10 || remaining < kGrowthRemainingSeconds))
      return;
    warned = true;
    if (line) line->end_line();
    options.warn(
        fmt::format("the ray tree is growing without bound: {:.3g} rays for {} of {} pixels in {:.0f} s "
                    "(max depth {}); at this rate the image takes at least {} more",
                    static_cast<double>(rays), done, all, elapsed,
                    std::min(scene.settings.max_depth, kMaxTraceDepth), rough_duration(remaining)));
  };
  auto watch = [&] {
    TraceWatch w;
    w.stop = options.stop;
    if (line || options.warn)
      w.tick = [&] {
        rays_traced.fetch_add(TraceWatch::kTickRays, std::memory_order_relaxed);
        report();
      };
    return w;
  };
  int next_band = 0;
  auto band_done = [&](int band) { return band_tiles[band].load(std::memory_order_acquire) == tiles_x; };
  // Hands on the complete bands, in order, from the next one due; nothing once stopped (the
  // image is not going to be finished).
  auto deliver = [&] {
    report();
    if (stopped()) return;
    for (; next_band < tiles_y && band_done(next_band); ++next_band) {
      const int first = next_band * kTileSize;
      on_rows(Rows{width, first, std::min(kTileSize, height - first), buffers.take(next_band)});
      buffers.give_back(next_band);
    }
  };

  if (threads == 1) {
    // One thread: the calling thread renders, and hands each band on as it completes (tiles go
    // in order).
    Tracer tracer(scene, world, watch());
    Antialiaser aa(options, camera);
    for (int tile = 0; tile < tile_count && !stopped(); ++tile)
      if (render_tile(tracer, tile, aa) || options.progress) deliver();
    thread_stats[0] = tracer.stats();
  } else {
    // Each thread renders; the one that completes a band hands on what is due, unless another
    // is already at it (that one then sees the band, or the next completion does). Whatever is
    // left goes on below, once all are done. A thread that fails (out of memory) stops the
    // others: its tile would never finish.
    std::mutex delivering;
    std::atomic<bool> failed{false};
    workers.run(threads, [&](int id) {
      try {
        Tracer tracer(scene, world, watch());
        Antialiaser aa(options, camera);
        for (int tile;
             !failed.load(std::memory_order_relaxed) && !stopped() && (tile = queue.next(id)) >= 0;) {
          if (render_tile(tracer, tile, aa) || options.progress) {
            std::unique_lock lock(delivering, std::try_to_lock);
            if (lock) deliver();
          }
        }
        thread_stats[id] = tracer.stats();
      } catch (...) {
        failed = true;
        throw;  // to run(), which rethrows it once every thread has stopped
      }
    });
    deliver();
  }
  const bool complete = next_band == tiles_y;
  if (line) {
    if (complete)
      line->finish(all, rays_traced.load());
    else
      line->end_line();
  }

  total.render_seconds = seconds_since(start);
  for (const RenderStats& s : thread_stats) add(total, s);
  if (stats) *stats = total;
  return complete;
}

Image render(const ir::Scene& scene, const RenderOptions& options, RenderStats* stats) {
  Image image;
  image.width = std::max(0, options.width);
  image.height = std::max(0, options.height);
  image.pixels.resize(static_cast<size_t>(image.width) * image.height);
  render_rows(
      scene, options,
      [&](const Rows& rows) {
        std::copy_n(rows.pixels, static_cast<size_t>(rows.count) * rows.width,
                    image.pixels.begin() + static_cast<ptrdiff_t>(rows.first) * rows.width);
      },
      stats);
  return image;
}

}  // namespace povc::trace
