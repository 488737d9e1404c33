// The povc process's allocation policy: every large block (1 MiB and up) is rounded up to whole
// 2 MiB pages and backed by them where the kernel offers them (transparent huge pages in
// "madvise" mode, as on Debian). Filling a big array then costs one page fault per 2 MiB, not
// 512. On a virtual machine a page fault can cost more than the work that fills the page: on
// the one measured, 16 us per 4 KiB fault against 0.2 ms per 2 MiB one; the 200,000-object
// scene's BVH build went from 0.66 s to 0.22 s, and its 9,900 faults in all down to 1,300.
// Small blocks keep malloc's usual path. Every form of delete goes to free(), which takes both.
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Blocks from this size up go on large pages. Lower saves more faults but costs memory: a block
// takes whole large pages (256 KiB would add 3-5 MB to every bench scene's peak).
constexpr std::size_t kLargeBlock = std::size_t{1} << 20;

void* allocate(std::size_t size, std::size_t alignment = alignof(std::max_align_t)) noexcept {
  if (size < kLargeBlock) {
    if (alignment <= alignof(std::max_align_t)) return std::malloc(size ? size : 1);
    // aligned_alloc wants a multiple of the alignment (a power of two).
    return std::aligned_alloc(alignment, (std::max<std::size_t>(size, 1) + alignment - 1) & ~(alignment - 1));
  }
  const std::size_t align = std::max(alignment, kHugePage);
  const std::size_t rounded = (size + align - 1) / align * align;
  void* p = std::aligned_alloc(align, rounded);
#ifdef MADV_HUGEPAGE
  if (p) madvise(p, rounded, MADV_HUGEPAGE);  // the tail too: it is ours. Only a hint.
#endif
  return p;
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
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
