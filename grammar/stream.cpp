// parse_streamed(): the text cut into runs of about run_bytes as it is parsed, each run parsed
// in its own arena by one of the stream's threads, and the runs handed on in file order (by
// whichever thread finds the next one due) and freed.
#include <algorithm>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>

#include "ast/arena.h"
#include "ast/chunk_cache.h"
#include "ast/node_pool.h"
#include "grammar/parser.h"
#include "grammar/runs.h"

namespace povc::grammar {

namespace {

// One run: its text, and once parsed its statements (in its arena) and its errors.
struct Run {
  const char* begin = nullptr;
  const char* end = nullptr;
  std::unique_ptr<ast::Arena> arena;
  std::span<const ast::Statement> statements;
  std::vector<Diagnostic> reported;
  std::optional<SyntaxError> error;
  std::vector<OpenBracket> open;  // the brackets open where a syntax error stopped the run
  std::exception_ptr failure;     // anything else a parse threw (out of memory)
  bool parsed = false;
};

class RunStream {
 public:
  RunStream(const SourceFile& file, uint32_t file_id, Diagnostics& diags, const StreamOptions& options)
      : file_(file),
        file_id_(file_id),
        diags_(diags),
        run_bytes_(std::max<size_t>(options.run_bytes, 1)),
        // At most 8, however many are asked for: each may hold a run's AST.
        threads_(std::clamp(options.threads ? options.threads : std::thread::hardware_concurrency(), 1u, 8u)),
        run_on_threads_(options.run_on_threads),
        rest_(file.text().data()) {}

  ~RunStream() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    room_.notify_all();
    for (auto& w : workers_) w.join();
  }

  bool run(const RunConsumer& consume) {
    if (threads_ <= 1 || file_.text().size() <= run_bytes_) {
      // Each run parsed here, just before it is consumed: one thread, or a small text.
      while (Run* r = cut_next()) {
        parse(*r);
        if (!deliver(*r, consume)) break;
      }
      return ok_;
    }
    // Every thread runs work(), which keeps whatever goes wrong for failure_.
    const std::function<void(int)> task = [this, &consume](int) { work(consume); };
    if (run_on_threads_)
      run_on_threads_(static_cast<int>(threads_), task);
    else
      run_on_own_threads(task);
    if (failure_) std::rethrow_exception(failure_);
    return ok_;
  }

 private:
  // run_on_threads' part when none is lent: task(0) here, the others on threads started for
  // them. Those that cannot be started leave their parts to the threads there are: work() ends
  // only once every run is consumed, however many run it.
  void run_on_own_threads(const std::function<void(int)>& task) {
    for (unsigned i = 1; i < threads_; ++i) {
      try {
        workers_.emplace_back([&task, i] { task(static_cast<int>(i)); });
      } catch (const std::system_error&) {
        break;  // fewer threads than asked for
      }
    }
    task(0);
    for (auto& w : workers_) w.join();
    workers_.clear();
  }

  // One of the stream's threads: it cuts the next run while fewer than threads + 1 are held,
  // parses it, and then hands on the runs that are due, in file order, unless another thread
  // is at it. So no thread waits for another to hand a run on, and a run is often consumed on
  // the core that parsed it (its AST still in that core's cache). With a consuming thread of
  // its own besides the parsers, there were three threads to two cores, and consuming took 40%
  // more CPU time than on one thread.
  void work(const RunConsumer& consume) {
    try {
      for (;;) {
        Run* r = nullptr;
        {
          std::unique_lock lock(mutex_);
          room_.wait(lock, [&] { return stop_ || all_cut_ || runs_.size() < consumed_ + threads_ + 1; });
          if (stop_ || all_cut_) break;
          r = cut_locked();
        }
        parse(*r);  // a failure inside the parse stays with its run
        {
          std::lock_guard lock(mutex_);
          r->parsed = true;
        }
        hand_on(consume);
      }
    } catch (...) {
      fail();  // cutting a run failed (out of memory)
      return;
    }
    hand_on(consume);
  }

  // Hands on the parsed runs due next, in order, unless another thread is doing so (that one
  // then sees the runs parsed before it stops, or the thread that parses the one it stopped at
  // comes here after).
  void hand_on(const RunConsumer& consume) {
    Run* r = nullptr;
    {
      std::lock_guard lock(mutex_);
      if (handing_on_ || stop_ || consumed_ == runs_.size() || !runs_[consumed_]->parsed) return;
      handing_on_ = true;
      r = runs_[consumed_].get();
    }
    for (;;) {
      bool go_on = false;
      try {
        go_on = deliver(*r, consume);
      } catch (...) {
        fail();  // the parse's own failure, or the consumer's
        return;
      }
      {
        std::lock_guard lock(mutex_);
        ++consumed_;
        stop_ = stop_ || !go_on;
        r = !stop_ && consumed_ < runs_.size() && runs_[consumed_]->parsed ? runs_[consumed_].get() : nullptr;
        if (!r) handing_on_ = false;
      }
      room_.notify_all();
      if (!r) return;
    }
  }

  // Stops the stream with the current exception, the first one kept.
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

  // Cuts the next run off the rest of the text (under the lock: runs start where the last
  // one ended). A text that cannot be cut further is one last run.
  Run* cut_locked() {
    const char* end = file_.text().data() + file_.text().size();
    const char* target = static_cast<size_t>(end - rest_) > run_bytes_ ? rest_ + run_bytes_ : end;
    const char* cut = target == end ? end : run_end(rest_, target, end);
    if (!cut) cut = end;
    auto run = std::make_unique<Run>();
    run->begin = rest_;
    run->end = cut;
    runs_.push_back(std::move(run));  // first: if it throws, nothing has been cut
    rest_ = cut;
    all_cut_ = cut == end;
    return runs_.back().get();
  }

  void parse(Run& r) const {
    try {
      r.arena = std::make_unique<ast::Arena>();
      ast::ArenaScope scope(*r.arena);
      // The builder is taken apart inside the scope: what a failed parse left on its stacks
      // goes back to the arena. The statements stay, in the arena, until it is released.
      ParsedRun parsed{Builder(file_id_, file_.text().data())};
      parse_run(r.begin, r.end, file_.path(), parsed);
      r.statements = r.arena->keep(std::move(parsed.builder.scene.statements));
      r.reported = std::move(parsed.builder.reported);
      r.error = parsed.error;
      if (r.error) r.open = parsed.builder.open;
    } catch (...) {
      r.failure = std::current_exception();
    }
  }

  // Reports a run's errors in file order and hands its statements on while no error has come;
  // then frees the run's AST. False after a syntax error: a one-pass parse stops there.
  bool deliver(Run& r, const RunConsumer& consume) {
    if (r.failure) std::rethrow_exception(r.failure);
    ok_ = report_run(r.reported, r.error, r.open, file_, file_id_, diags_) && ok_;
    if (ok_) consume(r.statements);
    r.statements = {};
    r.arena.reset();
    return !r.error;
  }

  const SourceFile& file_;
  const uint32_t file_id_;
  Diagnostics& diags_;
  const size_t run_bytes_;
  const unsigned threads_;
  const std::function<void(int, const std::function<void(int)>&)> run_on_threads_;
  bool ok_ = true;  // read and written only while handing runs on (one thread at a time)

  std::mutex mutex_;
  std::condition_variable room_;  // a run was consumed, or the stream stops
  std::vector<std::unique_ptr<Run>> runs_;
  const char* rest_;  // where the next run starts
  bool all_cut_ = false;
  size_t consumed_ = 0;
  bool handing_on_ = false;  // a thread is handing runs on
  bool stop_ = false;
  std::exception_ptr failure_;  // the first failure: a thread's own, a run's, or the consumer's
  std::vector<std::thread> workers_;
};

}  // namespace

bool parse_streamed(std::shared_ptr<const SourceFile> file, Diagnostics& diags, const RunConsumer& consume,
                    const StreamOptions& options) {
  const uint32_t id = diags.add_file(file);
  // Once the stream is gone (its runs freed), however it ended: no more AST is coming, and the
  // memory the runs' arenas kept for each other goes back.
  struct ReleaseChunks {
    ~ReleaseChunks() { ast::release_recycled_chunks(); }
  } release;
  RunStream stream(*file, id, diags, options);
  return stream.run(consume);
}

}  // namespace povc::grammar
