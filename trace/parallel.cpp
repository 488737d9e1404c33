#include "trace/parallel.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <system_error>

namespace povc::trace {

namespace {

#ifdef __linux__
void bind(pthread_t thread, int core) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(core, &one);
  pthread_setaffinity_np(thread, sizeof one, &one);  // a hint: nothing fails without it
}
#endif

// How many of `wanted` threads have room for their stacks under an address-space limit
// (ulimit -v): a thread's whole stack is reserved when it starts (8 MiB by default), and 1,023
// threads that took all the room (there are threads enough for that under 100 MB) left the work
// itself out of memory. They get at most a quarter of what the process has left; no limit, no
// cap.
int threads_with_room(int wanted) {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return wanted;
  size_t stack = size_t{8} << 20;
  pthread_attr_t attr;
  if (pthread_getattr_default_np(&attr) == 0) {
    pthread_attr_getstacksize(&attr, &stack);
    pthread_attr_destroy(&attr);
  }
  unsigned long pages = 0;  // the process's address space now: the first field of statm
  if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(statm, "%lu", &pages) != 1) pages = 0;
    std::fclose(statm);
  }
  const uint64_t page = static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
  const uint64_t used = pages * page, most = static_cast<uint64_t>(limit.rlim_cur);
  if (used >= most) return 0;
  const uint64_t room = (most - used) / 4 / (stack + page);  // a guard page each
  return static_cast<int>(std::min<uint64_t>(static_cast<uint64_t>(wanted), room));
}

}  // namespace

int available_cores() {
#ifdef __linux__
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  // Fails only on a machine of more than CPU_SETSIZE cores: then the count below is all there is.
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0) return std::max(1, CPU_COUNT(&allowed));
#endif
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Bound, the caller stays on the core it is on and each kept thread has another core of its
// own (while they last): on a virtual machine a new or woken thread was seen to join its
// waker's busy core while the other idled, for milliseconds at a time.
Workers::Workers(int threads, Binding binding) {
  const int others = threads_with_room(thread_count(threads) - 1);
  if (others <= 0) return;
  threads_.reserve(static_cast<size_t>(others));
  std::vector<int> cores;  // those the process may run on, the caller's first; empty: no binding
#ifdef __linux__
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  const int mine = binding == Binding::Cores ? sched_getcpu() : -1;
  if (mine >= 0 && sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_ISSET(mine, &allowed)) {
    cores.push_back(mine);
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &allowed) && c != mine) cores.push_back(c);
  }
#endif
  for (int id = 1; id <= others; ++id) {
    try {
      threads_.emplace_back([this, id] { work(id); });
    } catch (const std::system_error&) {
      break;  // fewer threads: the caller runs the parts no thread is kept for
    }
#ifdef __linux__
    if (static_cast<size_t>(id) < cores.size())
      bind(threads_.back().native_handle(), cores[static_cast<size_t>(id)]);
#endif
  }
#ifdef __linux__
  // The caller last: a thread inherits its starter's cores, and those past the cores' count
  // are left free.
  if (cores.size() > 1 && !threads_.empty()) {
    caller_mask_ = std::make_unique<cpu_set_t>(allowed);
    bind(pthread_self(), cores[0]);
  }
#endif
}

Workers::~Workers() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
#ifdef __linux__
  if (caller_mask_) pthread_setaffinity_np(pthread_self(), sizeof(cpu_set_t), caller_mask_.get());
#endif
}

void Workers::run(int parts, const std::function<void(int)>& task) {
  if (parts <= 0) return;
  const int kept = std::min(parts, size()) - 1;  // parts 1..kept go to kept threads
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    parts_ = kept + 1;
    pending_ = kept;
    failed_.assign(static_cast<size_t>(parts), nullptr);
    ++round_;
  }
  if (kept > 0) start_.notify_all();
  // The caller's parts: the first, and any beyond the kept threads. Each failure is kept apart
  // from the others, so the first by part is the one rethrown, whichever thread saw it first.
  for (int k = 0; k < parts; k = k == 0 ? kept + 1 : k + 1) {
    try {
      task(k);
    } catch (...) {
      failed_[static_cast<size_t>(k)] = std::current_exception();
    }
  }
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  task_ = nullptr;
  for (const std::exception_ptr& e : failed_)
    if (e) std::rethrow_exception(e);
}

void Workers::work(int id) {
  uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    start_.wait(lock, [&] { return stop_ || round_ != seen; });
    if (stop_) return;
    seen = round_;
    if (id >= parts_) continue;  // no part for this thread in this round
    const std::function<void(int)>* task = task_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      (*task)(id);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    failed_[static_cast<size_t>(id)] = failure;
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace povc::trace
