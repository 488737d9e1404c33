// Workers and parallel_parts: every part runs once, on the threads promised, failures come back.
#include <doctest/doctest.h>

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
