// The povc process's allocation policy: every large block (2 MiB and up) is aligned to and
// backed by 2 MiB pages where the kernel offers them (transparent huge pages in "madvise"
// mode, as on Debian). Filling a big array then costs one page fault per 2 MiB, not 512. On a
// virtual machine a first touch of fresh memory can cost more than the work that fills it:
// the 200,000-object scene's BVH build went from 0.66 s to 0.22 s. Small blocks keep malloc's
// usual path. Every form of delete goes to free(), which takes both kinds.
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

void* allocate(std::size_t size) noexcept {
  if (size < kHugePage) return std::malloc(size ? size : 1);
  void* p = std::aligned_alloc(kHugePage, (size + kHugePage - 1) / kHugePage * kHugePage);
#ifdef MADV_HUGEPAGE
  if (p) madvise(p, size / kHugePage * kHugePage, MADV_HUGEPAGE);  // only a hint
#endif
  return p;
}

void* allocate_or_throw(std::size_t size) {
  for (;;) {
    if (void* p = allocate(size)) return p;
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
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
