// The front end's entry points: read a scene file, and parse its text into the AST.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/scene.h"

namespace povc::grammar {

// Reads a scene file, a large one on up to 2 threads (`threads`: 0, one per core). A missing
// file, a directory or an unreadable file gets an error in diags and a null result.
std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags,
                                              unsigned threads = 0);

// Parses a scene. Registers the file with diags; on a syntax error (or a bad number) reports it
// and returns nothing. A large file is parsed on up to `threads` threads (0: one per core), in
// runs of whole statements; the result and the diagnostics are the same for any count.
std::optional<ast::Scene> parse(std::shared_ptr<const SourceFile> file, Diagnostics& diags,
                                unsigned threads = 0);

// A run of whole top-level statements of a streamed parse. Valid only while the consumer runs:
// its nodes are in an arena that is released when the consumer returns.
using RunConsumer = std::function<void(std::span<const ast::Statement>)>;

struct StreamOptions {
  unsigned threads = 0;  // parsing threads, at most 8; 0: one per core
  // About how much text a run holds. A run's AST is some 15 times its text, and up to threads + 1
  // runs are held: on a virtual machine, where fresh memory is dear, the less they take the
  // faster. With the runs consumed by the threads that parse them, --check on two cores (medians
  // of alternating runs), 256 KB -> 128 KB: 200,000 objects 0.150 -> 0.140 s, peak 84 -> 78 MB
  // (14 runs); 20,000 objects, peak 26 -> 20 MB. (Earlier, 512 -> 256 KB: 155 -> 137 MB.)
  size_t run_bytes = size_t{128} << 10;
  // Where the stream's threads come from: run_on_threads(n, task) calls task(0) .. task(n - 1)
  // at once, task(0) on the calling thread, and returns when all have returned (as
  // trace::Workers::run does). Unset, the stream starts its threads itself. A program that keeps
  // threads bound one to a core for its stages (povc: trace::Workers) lends them here: a thread
  // started afresh was placed on its starter's busy core and often waited there for a scheduler
  // tick or two while the other core idled. Lent instead, in 2-thread renders (medians of 21
  // alternating runs), parse + lower + build took 27 -> 24 ms on field_20000 and 10 -> 9 ms on
  // sphereflake, and the time outside the render 34.0 -> 31.2 ms and 14.6 -> 13.1 ms;
  // field_200000 226 -> 209 ms (11 runs).
  std::function<void(int n, const std::function<void(int)>& task)> run_on_threads;
};

// Parses a scene as parse() does, but hands its statements to `consume` run by run, in file
// order and one run at a time, from whichever of the stream's threads (the calling thread is
// one) finds the next run due, while the others parse the next few runs (at most threads + 1
// are held, parsed or being parsed). Each run lives in its own arena, freed as soon as it has been
// consumed, so that memory holds a few runs' AST, never the whole scene's. Diagnostics are
// parse()'s, whatever the threads and run sizes. Returns false on a syntax error (or a bad
// number); consume is not called from the first run with an error on, and what it made of the
// runs before is for the caller to drop.
bool parse_streamed(std::shared_ptr<const SourceFile> file, Diagnostics& diags, const RunConsumer& consume,
                    const StreamOptions& options = {});

namespace detail {
// Where parse() may cut the text into `parts` runs of whole statements (for tests).
std::vector<const char*> split_points(std::string_view text, size_t parts);
}  // namespace detail

}  // namespace povc::grammar
