#include "ast/node_pool.h"

#include <sys/mman.h>

#include <cstdlib>
#include <mutex>
#include <new>
#include <vector>

namespace povc::ast {

namespace {

constexpr std::size_t kChunk = std::size_t{2} << 20;  // one huge page
constexpr std::size_t kAlign = 16;
constexpr std::size_t kClasses = 16;  // sizes up to 256 bytes, in steps of 16

struct FreeBlock {
  FreeBlock* next;
};

// One pool per thread: no locking on the hot path. A block freed on another thread joins that
// thread's free list, which is harmless for blocks of one size.
struct Pool {
  FreeBlock* free[kClasses] = {};
  char* cursor = nullptr;
  char* end = nullptr;

  void* allocate(std::size_t cls) {
    if (FreeBlock* b = free[cls]) {
      free[cls] = b->next;
      return b;
    }
    const std::size_t bytes = (cls + 1) * kAlign;
    if (static_cast<std::size_t>(end - cursor) < bytes) refill();
    void* p = cursor;
    cursor += bytes;
    return p;
  }

  void refill() {
    void* chunk = std::aligned_alloc(kChunk, kChunk);
    if (!chunk) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(chunk, kChunk, MADV_HUGEPAGE);
#endif
    cursor = static_cast<char*>(chunk);
    end = cursor + kChunk;
  }
};

thread_local Pool pool;

std::size_t size_class(std::size_t size) { return (size + kAlign - 1) / kAlign - 1; }

}  // namespace

void* pool_allocate(std::size_t size) {
  if (size == 0 || size > kClasses * kAlign) return ::operator new(size);
  return pool.allocate(size_class(size));
}

void pool_free(void* p, std::size_t size) noexcept {
  if (!p) return;
  if (size == 0 || size > kClasses * kAlign) {
    ::operator delete(p);
    return;
  }
  auto* b = static_cast<FreeBlock*>(p);
  const std::size_t cls = size_class(size);
  b->next = pool.free[cls];
  pool.free[cls] = b;
}

}  // namespace povc::ast
