// The sanitizer build's self-test: a program linked as povc is (its allocator included) that
// makes one memory error on purpose, so that ctest can demand AddressSanitizer's report of it.
// A replaced operator new that takes large blocks from mmap hides both errors below, and the
// tests that expect the reports fail: they prove the sanitizers see povc's largest arrays.
//
//   sanitizer_selftest use-after-free   reads a 4 MiB block after deleting it
//   sanitizer_selftest leak             loses the only pointer to a 4 MiB block
//   sanitizer_selftest clean            the same allocations, freed properly: no report
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace {

constexpr std::size_t kBlock = std::size_t{4} << 20;

// Volatile, so that the compiler can neither elide the allocations nor keep the pointers
// anywhere the leak checker would take for a live reference.
char* volatile block = nullptr;

[[gnu::noinline]] void allocate() {
  block = new char[kBlock];
  std::memset(block, 1, kBlock);
}

[[gnu::noinline]] int use_after_free() {
  allocate();
  char* p = block;
  delete[] p;
  return static_cast<volatile char*>(p)[kBlock / 2];  // the error: the block is freed
}

[[gnu::noinline]] int leak() {
  allocate();
  block = nullptr;  // the error: the block can never be freed now
  return 0;
}

[[gnu::noinline]] int clean() {
  allocate();
  const int value = block[kBlock / 2];
  delete[] block;
  block = nullptr;
  return value - 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "use-after-free") == 0) return use_after_free() == 1 ? 0 : 1;
  if (argc == 2 && std::strcmp(argv[1], "leak") == 0) return leak();
  if (argc == 2 && std::strcmp(argv[1], "clean") == 0) return clean();
  std::fprintf(stderr, "usage: sanitizer_selftest use-after-free|leak|clean\n");
  return 2;
}
