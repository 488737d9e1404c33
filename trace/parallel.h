// Runs a loop over [0, n) on up to `threads` threads, one contiguous part each: the calling
// thread takes the first part. Below `min_per_thread` items a part, fewer threads are used (a
// thread costs tens of microseconds to start).
#pragma once

#include <algorithm>
#include <cstdint>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace povc::trace {

// 0 and below: one thread per core.
inline int thread_count(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Calls part(begin, end, index) for each part; returns how many parts there were (at least 1).
template <class Part>
int parallel_parts(uint32_t n, int threads, uint32_t min_per_thread, Part&& part) {
  const uint32_t most = std::max<uint32_t>(1, n / std::max<uint32_t>(min_per_thread, 1));
  const int parts = static_cast<int>(std::min<uint32_t>(static_cast<uint32_t>(thread_count(threads)), most));
  auto range = [&](int k) { return static_cast<uint32_t>(static_cast<uint64_t>(n) * k / parts); };
  // A part that throws (out of memory) is rethrown here once every thread has stopped.
  std::vector<std::exception_ptr> failed(parts);
  auto run = [&](int k) {
    try {
      part(range(k), range(k + 1), k);
    } catch (...) {
      failed[k] = std::current_exception();
    }
  };
  std::vector<std::thread> others;
  others.reserve(parts - 1);
  for (int k = 1; k < parts; ++k) {
    try {
      others.emplace_back(run, k);
    } catch (const std::system_error&) {
      run(k);  // no thread to be had: this one does the part
    }
  }
  run(0);
  for (std::thread& t : others) t.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  return parts;
}

}  // namespace povc::trace
