#include "ast/chunk_cache.h"

#include <sys/mman.h>

#include <cstdint>
#include <mutex>
#include <new>
#include <vector>

namespace povc::ast {

namespace {

// Chunks are mapped directly rather than taken from malloc: giving them back then really
// returns the memory, and malloc's own thresholds are left alone for the rest of the run.
void* map_chunk() {
  // Twice the size, then the unaligned ends are unmapped: mmap only promises page alignment.
  void* p = mmap(nullptr, 2 * kChunkBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<uintptr_t>(p);
  const uintptr_t aligned = (base + kChunkBytes - 1) & ~(uintptr_t{kChunkBytes} - 1);
  if (aligned > base) munmap(p, aligned - base);
  const uintptr_t tail = aligned + kChunkBytes;
  if (base + 2 * kChunkBytes > tail) munmap(reinterpret_cast<void*>(tail), base + 2 * kChunkBytes - tail);
#ifdef MADV_HUGEPAGE
  madvise(reinterpret_cast<void*>(aligned), kChunkBytes, MADV_HUGEPAGE);
#endif
  return reinterpret_cast<void*>(aligned);
}

// Chunks change hands once per 2 MiB of AST: a mutex costs nothing here.
struct RecycleList {
  std::mutex mutex;
  std::vector<void*> chunks;
};

RecycleList& recycled() {
  static RecycleList* list = new RecycleList;  // never destroyed: arenas may outlive statics
  return *list;
}

}  // namespace

void* take_chunk() {
  RecycleList& r = recycled();
  {
    std::lock_guard lock(r.mutex);
    if (!r.chunks.empty()) {
      void* chunk = r.chunks.back();  // the most recently used: the likeliest to be in cache
      r.chunks.pop_back();
      return chunk;
    }
  }
  return map_chunk();
}

void recycle_chunk(void* chunk) noexcept {
  RecycleList& r = recycled();
  std::lock_guard lock(r.mutex);
  try {
    r.chunks.push_back(chunk);
  } catch (const std::bad_alloc&) {
    munmap(chunk, kChunkBytes);  // no room to list it: give it back instead
  }
}

void release_recycled_chunks() noexcept {
  RecycleList& r = recycled();
  std::vector<void*> chunks;
  {
    std::lock_guard lock(r.mutex);
    chunks.swap(r.chunks);
  }
  for (void* c : chunks) munmap(c, kChunkBytes);
}

std::size_t recycled_chunk_count() {
  RecycleList& r = recycled();
  std::lock_guard lock(r.mutex);
  return r.chunks.size();
}

}  // namespace povc::ast
