// measure OUT COMMAND...: runs COMMAND and writes one line to OUT, "wall_s user_s system_s
// peak_rss_kb", to the microsecond; exits with COMMAND's status (128 + N if signal N ended it).
//
// What GNU time's "%e %U %S %M" gives, at a resolution that matters here: its %e has two
// decimals, and povc's runs last 0.26-0.42 s, so a 10 ms step is 2-4 % of one and moved a ratio
// of two such runs by up to twice that. The clock runs from just before the fork to just after
// the child is reaped; the CPU times and the peak memory are the child's (wait4). A small C++
// program, like GNU time, and not a script: a child's peak memory counts its parent's pages at
// the fork, which for a Python interpreter would be some 14 MB.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace {

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; }

double now() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + t.tv_nsec * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: measure OUT COMMAND...\n");
    return 2;
  }
  const double start = now();
  const pid_t child = fork();
  if (child < 0) {
    std::fprintf(stderr, "measure: fork: %s\n", std::strerror(errno));
    return 2;
  }
  if (child == 0) {
    execvp(argv[2], argv + 2);
    std::fprintf(stderr, "measure: cannot run %s: %s\n", argv[2], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  while (wait4(child, &status, 0, &usage) < 0) {
    if (errno != EINTR) {
      std::fprintf(stderr, "measure: wait4: %s\n", std::strerror(errno));
      return 2;
    }
  }
  const double wall = now() - start;
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out ||
      std::fprintf(out, "%.6f %.6f %.6f %ld\n", wall, seconds(usage.ru_utime), seconds(usage.ru_stime),
                   usage.ru_maxrss) < 0 ||
      std::fclose(out) != 0) {
    std::fprintf(stderr, "measure: cannot write %s\n", argv[1]);
    return 2;
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}
