// The povc process's allocation policy: a replaced global operator new, linked only where CMake's
// POVC_LARGE_PAGES says (never under the sanitizers, which it would blind). Fresh memory is what
// costs on a virtual machine (the kernel clears it, the host may have to supply it, and each
// 4 KiB fault traps), so large blocks are made to touch as little of it as they can:
//  - every large block (1 MiB and up) is whole 2 MiB pages of its own mapping, asked to be
//    transparent huge pages (one fault per 2 MiB, not 512) only where the first large block's
//    first 64 faults of 4 KiB show such faults dear: on some hosts a huge page is slower to supply
//    than the small faults it saves;
//  - a freed large block's pages stay mapped in a pool, and the next large blocks take them
//    before any fresh memory (mremap moves pages by their page tables: no copy, no fault), so
//    the later stages' arrays (the BVH's, the primitives') take the pages that the scene's text
//    and AST held;
//  - smaller blocks keep malloc's path, those of 64 KiB and up faulted in by one call as they
//    are handed out.
// A delete looks up only a pointer aligned to 2 MiB (every large block is) in the table of
// large blocks, and frees anything else. The measurements behind all this are in
// bench/history.md.
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Blocks from this size up are large. Lower saves more faults but costs memory: a block takes
// whole large pages.
constexpr std::size_t kLargeBlock = std::size_t{1} << 20;

// A medium block's whole pages are faulted in by one call as it is handed out, far cheaper than
// a trap per page; a block this size is nearly always filled (a vector's growth, a band of
// pixels, the scene's text).
constexpr std::size_t kPopulateFrom = std::size_t{64} << 10;

void populate([[maybe_unused]] void* p, [[maybe_unused]] std::size_t size) noexcept {
#if defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t kPage = 4096;
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t begin = (at + kPage - 1) & ~(kPage - 1), end = (at + size) & ~(kPage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);  // a hint
#endif
}

// Faults in the first pages of the fresh mapping at `begin` (at least 1 MiB) one by one, and
// tells whether that took long enough for 2 MiB pages to pay.
bool huge_pages_pay(std::uintptr_t begin) noexcept {
  constexpr int kPages = 64;
  constexpr double kDearFaultUs = 6;  // between the hosts where huge pages paid and where they did not
  auto* p = reinterpret_cast<volatile char*>(begin);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kPages; ++k) p[static_cast<std::size_t>(k) * 4096] = 0;
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  return us / kPages > kDearFaultUs;
}

struct Range {
  std::uintptr_t begin = 0;
  std::size_t bytes = 0;
};

// The large blocks handed out and the pooled pages, in fixed tables: the allocator itself must
// not allocate. With a table full, a block is an ordinary aligned one, freed by free().
class LargeBlocks {
 public:
  // A block of `bytes` (a multiple of kHugePage) aligned to kHugePage; nullptr if no memory
  // or no room in the table.
  void* allocate(std::size_t bytes) noexcept {
    std::lock_guard lock(mutex_);
    if (live_count_ == kMaxLive) return nullptr;
    const std::uintptr_t begin = reserve(bytes);
    if (!begin) return nullptr;
    // Pooled pages first, the most recently freed first (the likeliest to be in cache); the
    // rest of the block is left to fault in when it is first touched.
    std::size_t filled = 0;
    while (filled < bytes && pooled_count_ > 0) {
      Range& r = pooled_[pooled_count_ - 1];
      const std::size_t n = std::min(r.bytes, bytes - filled);
      void* to = reinterpret_cast<void*>(begin + filled);
      if (mremap(reinterpret_cast<void*>(r.begin), n, n, MREMAP_MAYMOVE | MREMAP_FIXED, to) == MAP_FAILED) {
        munmap(reinterpret_cast<void*>(r.begin), r.bytes);  // unmovable: given back instead
        --pooled_count_;
        continue;
      }
      filled += n;
      r.begin += n;
      r.bytes -= n;
      if (r.bytes == 0) --pooled_count_;
    }
    live_[live_count_++] = {begin, bytes};
    return reinterpret_cast<void*>(begin);
  }

  // Whether large blocks are asked to be 2 MiB pages.
  bool huge() noexcept {
    std::lock_guard lock(mutex_);
    return huge_ == Huge::Yes;
  }

  // Takes back a block from allocate(); false if `p` is not one.
  bool release(void* p) noexcept {
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    if (at == 0 || (at & (kHugePage - 1)) != 0) return false;
    std::lock_guard lock(mutex_);
    for (int k = 0; k < live_count_; ++k) {
      if (live_[k].begin != at) continue;
      const Range r = live_[k];
      live_[k] = live_[--live_count_];
      if (pooled_count_ < kMaxPooled) {
        pooled_[pooled_count_++] = r;
      } else {
        munmap(p, r.bytes);
      }
      return true;
    }
    return false;
  }

 private:
  // Fresh address space for `bytes`, aligned to kHugePage (mmap only promises 4 KiB): a larger
  // mapping with its unaligned ends cut off. 0 if there is none.
  std::uintptr_t reserve(std::size_t bytes) noexcept {
    void* p = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return 0;
    const auto base = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t begin = (base + kHugePage - 1) & ~(kHugePage - 1);
    if (begin > base) munmap(p, begin - base);
    const std::uintptr_t end = base + bytes + kHugePage;
    if (end > begin + bytes) munmap(reinterpret_cast<void*>(begin + bytes), end - (begin + bytes));
    if (huge_ == Huge::Undecided) huge_ = huge_pages_pay(begin) ? Huge::Yes : Huge::No;
#ifdef MADV_HUGEPAGE
    if (huge_ == Huge::Yes) madvise(reinterpret_cast<void*>(begin), bytes, MADV_HUGEPAGE);  // only a hint
#endif
    return begin;
  }

  enum class Huge : unsigned char { Undecided, Yes, No };
  Huge huge_ = Huge::Undecided;  // decided by the first block's faults

  static constexpr int kMaxLive = 4096;
  static constexpr int kMaxPooled = 4096;
  std::mutex mutex_;
  Range live_[kMaxLive];
  int live_count_ = 0;
  Range pooled_[kMaxPooled];
  int pooled_count_ = 0;
};

constinit LargeBlocks large_blocks;

void* allocate(std::size_t size, std::size_t alignment = alignof(std::max_align_t)) noexcept {
  if (size < kLargeBlock) {
    void* p = alignment <= alignof(std::max_align_t)
                  ? std::malloc(size ? size : 1)
                  // aligned_alloc wants a multiple of the alignment (a power of two).
                  : std::aligned_alloc(alignment,
                                       (std::max<std::size_t>(size, 1) + alignment - 1) & ~(alignment - 1));
    if (p && size >= kPopulateFrom) populate(p, size);
    return p;
  }
  const std::size_t align = std::max(alignment, kHugePage);
  const std::size_t rounded = (size + align - 1) / align * align;
  if (align == kHugePage) {
    if (void* p = large_blocks.allocate(rounded)) return p;
  }
  // A larger alignment than a large page (never asked for), or the table is full.
  void* p = std::aligned_alloc(align, rounded);
#ifdef MADV_HUGEPAGE
  if (p && large_blocks.huge()) madvise(p, rounded, MADV_HUGEPAGE);  // the tail too: it is ours. Only a hint.
#endif
  return p;
}

void deallocate(void* p) noexcept {
  if (!large_blocks.release(p)) std::free(p);
}

void* allocate_or_throw(std::size_t size, std::size_t alignment = alignof(std::max_align_t)) {
  for (;;) {
    if (void* p = allocate(size, alignment)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) { return allocate_or_throw(size); }
void* operator new[](std::size_t size) { return allocate_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
// Over-aligned types (the BVH's nodes and items, the primitives) come through these: they must
// take the same path, or their arrays miss the large pages.
void* operator new(std::size_t size, std::align_val_t a) {
  return allocate_or_throw(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return allocate_or_throw(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { deallocate(p); }
void operator delete[](void* p) noexcept { deallocate(p); }
void operator delete(void* p, std::size_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::size_t) noexcept { deallocate(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete(void* p, std::align_val_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::align_val_t) noexcept { deallocate(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { deallocate(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { deallocate(p); }
