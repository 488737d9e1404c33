#include "trace/parallel.h"

#include <system_error>

namespace povc::trace {

Workers::Workers(int threads) {
  const int others = thread_count(threads) - 1;
  threads_.reserve(static_cast<size_t>(others));
  for (int id = 1; id <= others; ++id) {
    try {
      threads_.emplace_back([this, id] { work(id); });
    } catch (const std::system_error&) {
      break;  // fewer threads: the caller runs the parts no thread is kept for
    }
  }
}

Workers::~Workers() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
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
