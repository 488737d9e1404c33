// Workers and parallel_parts: every part runs once, on the threads promised, failures come back.
#include <doctest/doctest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "trace/parallel.h"

using povc::trace::parallel_parts;
using povc::trace::Workers;

TEST_CASE("workers: each part runs once, whether fewer, as many or more parts than threads") {
  Workers workers(3);
  REQUIRE(workers.size() == 3);
  for (int parts : {1, 2, 3, 7}) {
    std::vector<std::atomic<int>> runs(static_cast<size_t>(parts));
    workers.run(parts, [&](int k) { ++runs[static_cast<size_t>(k)]; });
    for (int k = 0; k < parts; ++k) CHECK(runs[static_cast<size_t>(k)] == 1);
  }
}

TEST_CASE("workers: part 0 on the caller, the others each on a kept thread of its own") {
  Workers workers(3);
  std::mutex m;
  std::vector<std::thread::id> where(3);
  workers.run(3, [&](int k) {
    std::lock_guard lock(m);
    where[static_cast<size_t>(k)] = std::this_thread::get_id();
  });
  CHECK(where[0] == std::this_thread::get_id());
  CHECK(std::set<std::thread::id>(where.begin(), where.end()).size() == 3);
}

TEST_CASE("workers: one thread runs every part on the caller, in order") {
  Workers workers(1);
  CHECK(workers.size() == 1);
  std::vector<int> order;
  const std::thread::id caller = std::this_thread::get_id();
  workers.run(4, [&](int k) {
    CHECK(std::this_thread::get_id() == caller);
    order.push_back(k);
  });
  CHECK(order == std::vector<int>{0, 1, 2, 3});
}

TEST_CASE("workers: the first failing part's exception is rethrown once all are done, and they go on") {
  Workers workers(2);
  std::atomic<int> finished{0};
  try {
    workers.run(3, [&](int k) {
      if (k >= 1) throw std::runtime_error("part " + std::to_string(k));
      ++finished;
    });
    FAIL("nothing was thrown");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "part 1");
  }
  CHECK(finished == 1);
  int sum = 0;
  std::mutex m;
  workers.run(2, [&](int k) {
    std::lock_guard lock(m);
    sum += k + 1;
  });
  CHECK(sum == 3);
}

TEST_CASE("workers: a thousand rounds in a row, none lost") {
  Workers workers(2);
  std::atomic<int> runs{0};
  for (int round = 0; round < 1000; ++round) workers.run(2, [&](int) { ++runs; });
  CHECK(runs == 2000);
}

TEST_CASE("parallel_parts: contiguous parts that cover all n items, fewer below the minimum a part") {
  Workers workers(2);
  std::vector<std::atomic<int>> seen(1000);
  CHECK(parallel_parts(workers, 1000, 100, [&](uint32_t b, uint32_t e, int) {
          for (uint32_t i = b; i < e; ++i) ++seen[i];
        }) == 2);
  for (const auto& s : seen) CHECK(s == 1);
  CHECK(parallel_parts(workers, 150, 100, [](uint32_t b, uint32_t e, int) {
          CHECK(b == 0);
          CHECK(e == 150);
        }) == 1);
}

#ifdef __linux__
namespace {
cpu_set_t cores_of_this_thread() {
  cpu_set_t set;
  CPU_ZERO(&set);
  REQUIRE(pthread_getaffinity_np(pthread_self(), sizeof set, &set) == 0);
  return set;
}
int first_core(const cpu_set_t& set) {
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) return c;
  return -1;
}

// Restricts the calling thread to `cores` while it lives (as taskset does a process), then gives
// its old mask back.
class Restrict {
 public:
  explicit Restrict(const cpu_set_t& cores) : before_(cores_of_this_thread()) {
    REQUIRE(pthread_setaffinity_np(pthread_self(), sizeof cores, &cores) == 0);
  }
  ~Restrict() { pthread_setaffinity_np(pthread_self(), sizeof before_, &before_); }
  Restrict(const Restrict&) = delete;
  Restrict& operator=(const Restrict&) = delete;

 private:
  cpu_set_t before_;
};

bool within(const cpu_set_t& inner, const cpu_set_t& outer) {
  cpu_set_t both;
  CPU_AND(&both, &inner, &outer);
  return CPU_EQUAL(&both, &inner);
}
}  // namespace

TEST_CASE("thread_count: one thread per core of the affinity mask, not of the machine") {
  const cpu_set_t all = cores_of_this_thread();
  CHECK(povc::trace::available_cores() == CPU_COUNT(&all));
  CHECK(povc::trace::thread_count(0) == CPU_COUNT(&all));
  CHECK(povc::trace::thread_count(5) == 5);  // as many as asked for, whatever the mask
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first_core(all), &one);
  Restrict narrowed(one);
  CHECK(povc::trace::available_cores() == 1);
  CHECK(povc::trace::thread_count(0) == 1);
  CHECK(povc::trace::thread_count(-1) == 1);
  Workers workers(0);
  CHECK(workers.size() == 1);
}

TEST_CASE("workers: unbound (the default), no thread's cores change") {
  const cpu_set_t before = cores_of_this_thread();
  Workers workers(2);
  const cpu_set_t during = cores_of_this_thread();
  cpu_set_t kept;
  CPU_ZERO(&kept);
  workers.run(2, [&](int k) {
    if (k == 1) kept = cores_of_this_thread();
  });
  CHECK(CPU_EQUAL(&during, &before));
  CHECK(CPU_EQUAL(&kept, &before));
}

TEST_CASE("workers: bound, every thread stays within the caller's affinity mask") {
  // Every core but the first, as `taskset` would give a process; with two cores, one.
  cpu_set_t mask = cores_of_this_thread();
  if (CPU_COUNT(&mask) >= 2) CPU_CLR(first_core(mask), &mask);
  Restrict narrowed(mask);
  Workers workers(3, povc::trace::Binding::Cores);
  REQUIRE(workers.size() == 3);
  std::mutex m;
  std::vector<cpu_set_t> cores(3);
  workers.run(3, [&](int k) {
    std::lock_guard lock(m);
    cores[static_cast<size_t>(k)] = cores_of_this_thread();
  });
  for (const cpu_set_t& c : cores) {
    CHECK(CPU_COUNT(&c) >= 1);
    CHECK(within(c, mask));
  }
}

TEST_CASE(
    "workers: bound, the caller keeps one core and the kept thread another while they live, then the "
    "caller's "
    "cores come back") {
  const cpu_set_t before = cores_of_this_thread();
  {
    Workers workers(2, povc::trace::Binding::Cores);
    const cpu_set_t during = cores_of_this_thread();
    cpu_set_t kept;
    CPU_ZERO(&kept);
    workers.run(2, [&](int k) {
      if (k == 1) kept = cores_of_this_thread();
    });
    if (CPU_COUNT(&before) >= 2) {
      CHECK(CPU_COUNT(&during) == 1);
      CHECK(CPU_COUNT(&kept) == 1);
      CHECK(first_core(kept) != first_core(during));
    } else {
      CHECK(CPU_EQUAL(&during, &before));  // one core: nothing to share out
    }
  }
  const cpu_set_t after = cores_of_this_thread();
  CHECK(CPU_EQUAL(&after, &before));
}
#endif
