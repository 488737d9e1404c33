// Workers: threads kept for a stage's parallel loops, and parallel_parts(), a loop over [0, n)
// cut into one contiguous part per thread (the calling thread takes the first). povc's parallel
// runtime: the BVH's build and the render run on it, and povc lends it to the parse stream.
//
// The threads are started once and reused, loop after loop: a thread started afresh for each
// loop was nearly always placed on its parent's busy core and waited there for a scheduler tick.
#pragma once

#ifdef __linux__
#include <sched.h>
#endif

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace povc::trace {

// How many cores the calling thread may run on (its affinity mask, as taskset, cgroups' cpusets
// or a batch system set it), at least 1; all the machine's where there is no mask to read.
int available_cores();

// 0 and below: one thread per core the process may run on.
inline int thread_count(int threads) { return threads > 0 ? threads : available_cores(); }

// Whether Workers pin their threads to cores. Pinning assumes the process has the cores of its
// affinity mask to itself, so it is only done on request (povc --bind-threads).
enum class Binding { None, Cores };

class Workers {
 public:
  // thread_count(threads) threads in all: the caller, and the others kept here (fewer if the
  // system has no more to give, or an address-space limit leaves no room for their stacks,
  // parallel.cpp). With Binding::Cores, while they live the caller is bound to the core it is on
  // and each kept thread to another core of the caller's affinity mask (while there are cores),
  // so a thread the caller starts meanwhile shares its core; with Binding::None the scheduler
  // places them all.
  explicit Workers(int threads, Binding binding = Binding::None);
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  // The threads a loop can use, the caller's included.
  int size() const { return static_cast<int>(threads_.size()) + 1; }

  // Calls task(k) for each k in [0, parts): 0 on the calling thread, 1 to size() - 1 on the kept
  // threads, any more on the calling thread after its own. Returns once every part is done,
  // then rethrows the first part's exception (out of memory). A task must not call run().
  void run(int parts, const std::function<void(int)>& task);

 private:
  void work(int id);

  std::mutex mutex_;
  std::condition_variable start_;  // a round of parts begins, or the workers stop
  std::condition_variable done_;   // the last kept thread's part of a round ended
  const std::function<void(int)>* task_ = nullptr;
  int parts_ = 0;
  uint64_t round_ = 0;
  int pending_ = 0;  // kept threads still in the round
  bool stop_ = false;
  std::vector<std::exception_ptr> failed_;  // per part
  std::vector<std::thread> threads_;
#ifdef __linux__
  std::unique_ptr<cpu_set_t> caller_mask_;  // the caller's cores before, given back at the end
#endif
};

// Calls part(begin, end, index) for each part of [0, n), one per thread, on `workers`; returns
// how many parts there were (at least 1). Below `min_per_thread` items a part, fewer parts (a
// loop that small is over before a thread could help).
template <class Part>
int parallel_parts(Workers& workers, uint32_t n, uint32_t min_per_thread, Part&& part) {
  const uint32_t most = std::max<uint32_t>(1, n / std::max<uint32_t>(min_per_thread, 1));
  const int parts = static_cast<int>(std::min<uint32_t>(static_cast<uint32_t>(workers.size()), most));
  auto range = [&](int k) { return static_cast<uint32_t>(static_cast<uint64_t>(n) * k / parts); };
  workers.run(parts, [&](int k) { part(range(k), range(k + 1), k); });
  return parts;
}

}  // namespace povc::trace
