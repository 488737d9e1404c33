// lex_streamed(): the text cut into runs as it is lexed, each run lexed by one of the stream's
// threads, and the runs handed on in file order (by whichever thread finds the next one due).
#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "grammar/lexer.h"

namespace povc::grammar {

namespace {

struct Run {
  const char* begin = nullptr;
  const char* end = nullptr;
  std::shared_ptr<const ast::TokenFile> tokens;  // null after an error
  Diagnostics diags;                             // the run's own, moved into the stream's in file order
  std::exception_ptr failure;                    // anything else the lexer threw (out of memory)
  bool lexed = false;
};

class RunStream {
 public:
  RunStream(std::shared_ptr<const SourceFile> source, uint32_t file_id, Diagnostics& diags,
            const StreamOptions& options)
      : source_(std::move(source)),
        file_id_(file_id),
        diags_(diags),
        run_bytes_(std::max<size_t>(options.run_bytes, 1)),
        threads_(std::clamp(options.threads ? options.threads : std::thread::hardware_concurrency(), 1u, 8u)),
        run_on_threads_(options.run_on_threads),
        rest_(source_->text().data()) {}

  bool run(const std::function<bool(std::shared_ptr<const ast::TokenFile>)>& consume) {
    if (threads_ <= 1 || source_->text().size() <= run_bytes_) {
      while (Run* r = cut_next()) {
        lex(*r);
        if (!deliver(*r, consume)) break;
      }
      return ok_;
    }
    const std::function<void(int)> task = [this, &consume](int) { work(consume); };
    if (run_on_threads_) {
      run_on_threads_(static_cast<int>(threads_), task);
    } else {
      run_on_own_threads(task);
    }
    if (failure_) std::rethrow_exception(failure_);
    return ok_;
  }

 private:
  void run_on_own_threads(const std::function<void(int)>& task) {
    std::vector<std::thread> workers;
    for (unsigned i = 1; i < threads_; ++i) {
      try {
        workers.emplace_back([&task, i] { task(static_cast<int>(i)); });
      } catch (const std::system_error&) {
        break;  // fewer threads than asked for: work() ends only once every run is consumed
      }
    }
    task(0);
    for (auto& w : workers) w.join();
  }

  // One of the stream's threads: it cuts the next run while fewer than threads + 1 are held,
  // lexes it, and then hands on the runs that are due, in file order, unless another thread
  // is at it; so no thread waits for another to hand a run on.
  void work(const std::function<bool(std::shared_ptr<const ast::TokenFile>)>& consume) {
    try {
      for (;;) {
        Run* r = nullptr;
        {
          std::unique_lock lock(mutex_);
          room_.wait(lock, [&] { return stop_ || all_cut_ || runs_.size() < consumed_ + threads_ + 1; });
          if (stop_ || all_cut_) break;
          r = cut_locked();
        }
        lex(*r);
        {
          std::lock_guard lock(mutex_);
          r->lexed = true;
        }
        hand_on(consume);
      }
    } catch (...) {
      fail();
      return;
    }
    hand_on(consume);
  }

  void hand_on(const std::function<bool(std::shared_ptr<const ast::TokenFile>)>& consume) {
    Run* r = nullptr;
    {
      std::lock_guard lock(mutex_);
      if (handing_on_ || stop_ || consumed_ == runs_.size() || !runs_[consumed_]->lexed) return;
      handing_on_ = true;
      r = runs_[consumed_].get();
    }
    for (;;) {
      bool go_on = false;
      try {
        go_on = deliver(*r, consume);
      } catch (...) {
        fail();
        return;
      }
      {
        std::lock_guard lock(mutex_);
        ++consumed_;
        stop_ = stop_ || !go_on;
        r = !stop_ && consumed_ < runs_.size() && runs_[consumed_]->lexed ? runs_[consumed_].get() : nullptr;
        if (!r) handing_on_ = false;
      }
      room_.notify_all();
      if (!r) return;
    }
  }

  void fail() {
    {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
      stop_ = true;
      handing_on_ = false;
    }
    room_.notify_all();
  }

  Run* cut_next() {
    std::lock_guard lock(mutex_);
    return all_cut_ ? nullptr : cut_locked();
  }

  Run* cut_locked() {
    const char* end = source_->text().data() + source_->text().size();
    const char* target = static_cast<size_t>(end - rest_) > run_bytes_ ? rest_ + run_bytes_ : end;
    const char* cut = target == end ? end : detail::run_end(rest_, target, end);
    if (!cut) cut = end;
    auto run = std::make_unique<Run>();
    run->begin = rest_;
    run->end = cut;
    runs_.push_back(std::move(run));
    rest_ = cut;
    all_cut_ = cut == end;
    return runs_.back().get();
  }

  void lex(Run& r) const {
    try {
      r.tokens = grammar::lex(source_, file_id_, r.begin, r.end, r.diags);
    } catch (...) {
      r.failure = std::current_exception();
    }
  }

  // Reports a run's diagnostics in file order and hands its tokens on while no error has come;
  // then lets the run go. False after an error or when the consumer is done.
  bool deliver(Run& r, const std::function<bool(std::shared_ptr<const ast::TokenFile>)>& consume) {
    if (r.failure) std::rethrow_exception(r.failure);
    diags_.append(std::move(r.diags));
    bool go_on = false;
    if (!r.tokens) {
      ok_ = false;
    } else if (ok_) {
      go_on = consume(std::move(r.tokens));
    }
    r.tokens.reset();
    return go_on && ok_;
  }

  std::shared_ptr<const SourceFile> source_;
  const uint32_t file_id_;
  Diagnostics& diags_;
  const size_t run_bytes_;
  const unsigned threads_;
  const std::function<void(int, const std::function<void(int)>&)> run_on_threads_;
  bool ok_ = true;

  std::mutex mutex_;
  std::condition_variable room_;
  std::vector<std::unique_ptr<Run>> runs_;
  const char* rest_;
  bool all_cut_ = false;
  size_t consumed_ = 0;
  bool handing_on_ = false;
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace

bool lex_streamed(std::shared_ptr<const SourceFile> source, uint32_t file_id, Diagnostics& diags,
                  const std::function<bool(std::shared_ptr<const ast::TokenFile>)>& consume,
                  const StreamOptions& options) {
  RunStream stream(std::move(source), file_id, diags, options);
  return stream.run(consume);
}

}  // namespace povc::grammar
