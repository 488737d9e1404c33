// povc's allocator (tools/large_pages.cpp), which this test binary runs on as povc does: large
// blocks are whole 2 MiB pages, and a freed one's pages are moved into the next large blocks;
// medium blocks are faulted in as they are handed out.
#include <doctest/doctest.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <new>
#include <vector>

namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

// Every byte of [p, p + bytes) equals `value`. A new block's bytes are read before anything is
// written to them on purpose: what they hold tells moved pages from fresh ones.
bool all_bytes(const void* p, std::size_t bytes, unsigned char value) {
  const auto* c = static_cast<const unsigned char*>(p);
  for (std::size_t k = 0; k < bytes; ++k)
    if (c[k] != value) return false;  // NOLINT(clang-analyzer-core.UndefinedBinaryOperatorResult)
  return true;
}

// The process's resident memory in bytes, from /proc (0 where there is none).
std::size_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0, resident = 0;
  const int read = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return read == 2 ? resident * 4096 : 0;
}

}  // namespace

TEST_CASE("large pages: a large block is aligned to 2 MiB and all of it can be written") {
  for (const std::size_t bytes : {kMiB, 3 * kMiB + 5, 9 * kMiB}) {
    CAPTURE(bytes);
    void* p = ::operator new(bytes);
    CHECK(reinterpret_cast<std::uintptr_t>(p) % (2 * kMiB) == 0);
    std::memset(p, 0x5a, bytes);
    CHECK(all_bytes(p, bytes, 0x5a));
    ::operator delete(p);
  }
  // A small block is malloc's, aligned as asked.
  void* small = ::operator new (100, std::align_val_t{64});
  CHECK(reinterpret_cast<std::uintptr_t>(small) % 64 == 0);
  ::operator delete (small, std::align_val_t{64});
  // Alignment beyond a large page takes the fallback path, and is kept.
  void* wide = ::operator new (3 * kMiB, std::align_val_t{4 * kMiB});
  CHECK(reinterpret_cast<std::uintptr_t>(wide) % (4 * kMiB) == 0);
  std::memset(wide, 1, 3 * kMiB);
  ::operator delete (wide, std::align_val_t{4 * kMiB});
  ::operator delete(nullptr);
}

TEST_CASE("large pages: a freed block's pages are the next block's, not fresh memory") {
  // Fresh memory reads as zeros; moved pages keep what was written to them.
  void* first = ::operator new(4 * kMiB);
  std::memset(first, 0xab, 4 * kMiB);
  ::operator delete(first);
  void* second = ::operator new(4 * kMiB);
  CHECK(all_bytes(second, 4 * kMiB, 0xab));
  ::operator delete(second);

  // Pieces of several freed blocks make one larger block, the last freed first.
  void* a = ::operator new(2 * kMiB);
  void* b = ::operator new(2 * kMiB);
  std::memset(a, 1, 2 * kMiB);
  std::memset(b, 2, 2 * kMiB);
  ::operator delete(a);
  ::operator delete(b);
  auto* joined = static_cast<unsigned char*>(::operator new(6 * kMiB));
  CHECK(all_bytes(joined, 2 * kMiB, 2));
  CHECK(all_bytes(joined + 2 * kMiB, 2 * kMiB, 1));
  std::memset(joined, 3, 6 * kMiB);  // all of it, fresh part included, is writable
  CHECK(all_bytes(joined, 6 * kMiB, 3));
  ::operator delete(joined);
}

TEST_CASE("large pages: a block made after one is freed takes no more memory") {
  const std::size_t bytes = 64 * kMiB;
  void* first = ::operator new(bytes);
  std::memset(first, 7, bytes);
  ::operator delete(first);
  const std::size_t before = resident_bytes();
  REQUIRE(before > 0);
  void* second = ::operator new(bytes);
  std::memset(second, 8, bytes);
  const std::size_t after = resident_bytes();
  ::operator delete(second);
  // Without the pool the first block's pages go back when it is freed, and the second's are
  // fresh: the resident total would rise by the block's size in between. Here it may not rise
  // (a little slack for the test's own pages).
  CHECK(after <= before + 4 * kMiB);
}

TEST_CASE("large pages: a medium block's pages are all in memory before it is first written") {
  // Faulted in by one call as it is handed out (a trap per page costs far more on a virtual
  // machine). mincore tells which pages of a range are resident.
  constexpr std::size_t kPage = 4096;
  for (const std::size_t bytes : {std::size_t{96} << 10, std::size_t{900} << 10}) {
    CAPTURE(bytes);
    void* p = ::operator new(bytes);
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t begin = (at + kPage - 1) & ~(kPage - 1), end = (at + bytes) & ~(kPage - 1);
    std::vector<unsigned char> resident((end - begin) / kPage);
    REQUIRE(mincore(reinterpret_cast<void*>(begin), end - begin, resident.data()) == 0);
    std::size_t in_memory = 0;
    for (unsigned char r : resident) in_memory += r & 1;
    CHECK(in_memory == resident.size());
    ::operator delete(p);
  }
}
