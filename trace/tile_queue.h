// The order in which render threads take an image's tiles. Each thread owns a strip of tile
// columns and walks it band by band, left to right, so the tiles it renders one after another
// are neighbours, as with one thread: dealt out in turn instead (tile k to one thread, k + 1 to
// the other), each core's caches held less of what its next tile needed. A thread whose strip is
// done takes the next tile of the strip furthest behind, so bands still complete nearly in order
// (the image is written as they do) and no thread idles while tiles are left.
#pragma once

#include <algorithm>
#include <mutex>
#include <vector>

namespace povc::trace {

class TileQueue {
 public:
  // Tiles are numbered band-major: tile = band * tiles_x + column.
  TileQueue(int tiles_x, int tiles_y, int strips) : tiles_x_(tiles_x), tiles_y_(tiles_y) {
    strips = std::max(strips, 1);
    for (int s = 0; s < strips; ++s) {
      const int first = tiles_x * s / strips, last = tiles_x * (s + 1) / strips;
      if (first < last) strips_.push_back(Strip{first, last - first, 0});
    }
  }

  // The next tile for the thread that owns strip `strip`, or -1 when every tile is taken.
  // One lock per tile: a tile takes hundreds of microseconds to render.
  int next(int strip) {
    std::lock_guard lock(mutex_);
    if (strips_.empty()) return -1;
    Strip* from = strip >= 0 && strip < static_cast<int>(strips_.size()) ? &strips_[strip] : nullptr;
    if (!from || from->done == total(*from)) {
      from = nullptr;
      for (Strip& s : strips_)
        if (s.done < total(s) && (!from || band_of(s) < band_of(*from))) from = &s;
      if (!from) return -1;
    }
    const int k = from->done++;
    return (k / from->width) * tiles_x_ + from->first + k % from->width;
  }

 private:
  struct Strip {
    int first;  // its first tile column
    int width;  // its tile columns
    int done;   // its tiles taken, band-major
  };
  int total(const Strip& s) const { return s.width * tiles_y_; }
  static int band_of(const Strip& s) { return s.done / s.width; }

  const int tiles_x_, tiles_y_;
  std::vector<Strip> strips_;
  std::mutex mutex_;
};

}  // namespace povc::trace
