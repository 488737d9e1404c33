// An arena: the memory of one AST (a run of a streamed parse), given back all at once. Releasing
// it frees every node made in it without running a destructor, which for a million nodes costs
// nothing instead of a walk over the tree; its chunks go to the recycle list
// (ast/chunk_cache.h) for the next arena. An ArenaScope (ast/node_pool.h) makes an arena the
// target of a thread's pooled nodes, Lists and Optionals.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace povc::ast {

class Arena {
 public:
  static constexpr std::size_t kAlign = 16;
  static constexpr std::size_t kClasses = 16;
  // Blocks up to this size come in size classes (steps of 16 bytes) and are reused when freed.
  static constexpr std::size_t kMaxBlock = kClasses * kAlign;

  Arena() = default;
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;
  // Releases everything made in the arena; no destructor runs.
  ~Arena();

  // `size` bytes, aligned to 16. Any size: a block too large for the size classes is carved
  // from a chunk, or gets chunks of its own.
  void* allocate(std::size_t size) {
    if (size - 1 < kMaxBlock) {  // 1..256: the common case, kept inline
      const std::size_t cls = (size - 1) / kAlign;
      if (FreeBlock* b = free_[cls]) {
        free_[cls] = b->next;
        return b;
      }
      const std::size_t bytes = (cls + 1) * kAlign;
      if (static_cast<std::size_t>(end_ - cursor_) >= bytes) {
        void* p = cursor_;
        cursor_ += bytes;
        return p;
      }
    }
    return allocate_slow(size);
  }

  // A block of a size class goes on its free list for the next allocation of that size; a
  // larger one stays where it is until the arena is released (only a List's growth frees one).
  void free(void* p, std::size_t size) noexcept {
    if (!p || size - 1 >= kMaxBlock) return;
    auto* b = static_cast<FreeBlock*>(p);
    const std::size_t cls = (size - 1) / kAlign;
    b->next = free_[cls];
    free_[cls] = b;
  }

  // Moves `value` into the arena, where it is never destroyed. For a container whose memory is
  // all the arena's (a List filled under an ArenaScope): it then goes with the arena, without
  // its elements being destroyed one by one.
  template <typename T>
  T& keep(T&& value) {
    using U = std::remove_cvref_t<T>;
    static_assert(alignof(U) <= kAlign);
    return *new (allocate(sizeof(U))) U(std::forward<T>(value));
  }

  // Whether p points into memory of this arena (for tests).
  bool owns(const void* p) const;
  // How many chunks the arena holds, dedicated ones included (for tests).
  std::size_t chunk_count() const { return chunks_.size(); }

 private:
  struct FreeBlock {
    FreeBlock* next;
  };
  struct Mapping {
    void* begin;
    std::size_t bytes;
  };

  void* allocate_slow(std::size_t size);
  // Takes `bytes` from the current chunk, starting a new chunk when it does not fit.
  void* carve(std::size_t bytes);

  FreeBlock* free_[kClasses] = {};
  char* cursor_ = nullptr;
  char* end_ = nullptr;
  std::vector<void*> chunks_;       // from the chunk cache; recycled on release
  std::vector<Mapping> oversized_;  // blocks larger than a chunk; unmapped on release
};

}  // namespace povc::ast
