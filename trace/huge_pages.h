// A hint for large arrays about to be filled: back them with 2 MiB pages, so that filling one
// takes a page fault per 2 MiB rather than per 4 KiB. On a virtual machine a first touch of
// fresh memory can cost more than the work that fills it.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace povc {

inline void advise_huge_pages([[maybe_unused]] const void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace povc
