#include "ast/arena.h"

#include <sys/mman.h>

#include <cstdint>

#include "ast/chunk_cache.h"

namespace povc::ast {

namespace {

// A block up to this size is carved from the current chunk (a run's statement list is one, of a
// few hundred KB), so a chunk is at most a quarter short when a new one has to be started; a
// larger block gets a chunk to itself.
constexpr std::size_t kCarveLimit = kChunkBytes / 4;

}  // namespace

Arena::~Arena() {
  for (void* c : chunks_) recycle_chunk(c);
  for (const Mapping& m : oversized_) munmap(m.begin, m.bytes);
}

void* Arena::allocate_slow(std::size_t size) {
  if (size == 0) size = 1;
  const std::size_t bytes = (size + kAlign - 1) / kAlign * kAlign;
  if (bytes <= kCarveLimit) return carve(bytes);
  if (bytes <= kChunkBytes) {
    chunks_.reserve(chunks_.size() + 1);
    void* c = take_chunk();
    chunks_.push_back(c);
    return c;
  }
  oversized_.reserve(oversized_.size() + 1);
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  oversized_.push_back({p, bytes});
  return p;
}

void* Arena::carve(std::size_t bytes) {
  if (static_cast<std::size_t>(end_ - cursor_) < bytes) {
    chunks_.reserve(chunks_.size() + 1);  // so that a failure leaves no chunk unlisted
    cursor_ = static_cast<char*>(take_chunk());
    end_ = cursor_ + kChunkBytes;
    chunks_.push_back(cursor_);
  }
  void* p = cursor_;
  cursor_ += bytes;
  return p;
}

bool Arena::owns(const void* p) const {
  const auto at = reinterpret_cast<uintptr_t>(p);
  for (void* c : chunks_) {
    const auto begin = reinterpret_cast<uintptr_t>(c);
    if (at >= begin && at < begin + kChunkBytes) return true;
  }
  for (const Mapping& m : oversized_) {
    const auto begin = reinterpret_cast<uintptr_t>(m.begin);
    if (at >= begin && at < begin + m.bytes) return true;
  }
  return false;
}

}  // namespace povc::ast
