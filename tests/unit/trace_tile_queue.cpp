// The render threads' tile order: each strip band by band, then the strip furthest behind.
// Expected orders worked out by hand from the tile numbering (band * tiles_x + column).
#include <doctest/doctest.h>

#include <algorithm>
#include <thread>
#include <vector>

#include "trace/tile_queue.h"

using povc::trace::TileQueue;

namespace {

std::vector<int> take(TileQueue& q, int strip, int n) {
  std::vector<int> got;
  for (int i = 0; i < n; ++i) got.push_back(q.next(strip));
  return got;
}

}  // namespace

TEST_CASE("tile queue: one strip is the image in reading order") {
  TileQueue q(3, 2, 1);
  CHECK(take(q, 0, 7) == std::vector<int>{0, 1, 2, 3, 4, 5, -1});
}

TEST_CASE("tile queue: two strips of a 4 x 3 image, each band by band over its own columns") {
  TileQueue q(4, 3, 2);
  CHECK(take(q, 0, 3) == std::vector<int>{0, 1, 4});  // columns 0-1: bands 0, 0, 1
  CHECK(take(q, 1, 2) == std::vector<int>{2, 3});     // columns 2-3: band 0
}

TEST_CASE("tile queue: a thread whose strip is done takes the next tile of the strip furthest behind") {
  TileQueue q(4, 2, 2);
  CHECK(take(q, 0, 4) == std::vector<int>{0, 1, 4, 5});  // strip 0 is done
  CHECK(take(q, 0, 2) == std::vector<int>{2, 3});        // strip 1, in its own order
  CHECK(take(q, 1, 1) == std::vector<int>{6});
  CHECK(take(q, 0, 2) == std::vector<int>{7, -1});
}

TEST_CASE("tile queue: of the unfinished strips, the one at the earliest band is taken from") {
  TileQueue q(6, 3, 3);  // strips of 2 columns: 0-1, 2-3, 4-5
  take(q, 0, 6);         // strip 0 done
  CHECK(q.next(1) == 2);
  CHECK(q.next(1) == 3);
  CHECK(q.next(1) == 8);  // strip 1 is in band 1, strip 2 in band 0
  CHECK(q.next(0) == 4);  // so strip 2's first tile
}

TEST_CASE("tile queue: more strips than columns, and a strip no thread owns") {
  TileQueue q(2, 2, 5);  // two strips of one column; the other three are empty
  CHECK(take(q, 4, 5) == std::vector<int>{0, 1, 2, 3, -1});
  TileQueue none(0, 4, 2);
  CHECK(none.next(0) == -1);
}

TEST_CASE("tile queue: threads taking at once get every tile exactly once") {
  TileQueue q(37, 23, 3);
  std::vector<std::vector<int>> got(3);
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&, t] {
      for (int tile; (tile = q.next(t)) >= 0;) got[t].push_back(tile);
    });
  for (std::thread& t : threads) t.join();
  std::vector<int> all;
  for (const auto& g : got) all.insert(all.end(), g.begin(), g.end());
  std::sort(all.begin(), all.end());
  REQUIRE(all.size() == 37u * 23u);
  for (int i = 0; i < static_cast<int>(all.size()); ++i) CHECK(all[i] == i);
}
