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
}  // namespace

TEST_CASE(
    "workers: the caller keeps one core and the kept thread another while they live, then the caller's cores "
    "come back") {
  const cpu_set_t before = cores_of_this_thread();
  {
    Workers workers(2);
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
