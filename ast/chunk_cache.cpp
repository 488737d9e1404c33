#include "ast/chunk_cache.h"

#include <mutex>
#include <new>
#include <vector>

namespace povc::ast {

namespace {

// Chunks come from operator new, aligned to their size: in povc that is the process's large-page
// allocator, which backs them with a huge page each and, once they are released, hands their
// pages on to the later stages' large arrays.
void* new_chunk() { return ::operator new (kChunkBytes, std::align_val_t{kChunkBytes}); }
void delete_chunk(void* chunk) noexcept { ::operator delete (chunk, std::align_val_t{kChunkBytes}); }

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
  return new_chunk();
}

void recycle_chunk(void* chunk) noexcept {
  RecycleList& r = recycled();
  std::lock_guard lock(r.mutex);
  try {
    r.chunks.push_back(chunk);
  } catch (const std::bad_alloc&) {
    delete_chunk(chunk);  // no room to list it: give it back instead
  }
}

void release_recycled_chunks() noexcept {
  RecycleList& r = recycled();
  std::vector<void*> chunks;
  {
    std::lock_guard lock(r.mutex);
    chunks.swap(r.chunks);
  }
  for (void* c : chunks) delete_chunk(c);
}

std::size_t recycled_chunk_count() {
  RecycleList& r = recycled();
  std::lock_guard lock(r.mutex);
  return r.chunks.size();
}

}  // namespace povc::ast
