// The library entry point: a scene file compiled into the render IR. The command line, the
// tests and the fuzzer call this; none of them wires the stages by hand.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "ast/diagnostics.h"
#include "trace/ir.h"

namespace povc::lower {

struct CompileOptions {
  ir::Compat compat = ir::Compat::Assignment;
  std::optional<int> max_depth;      // --max-depth overrides the scene's max_trace_level
  std::optional<double> min_weight;  // --min-weight overrides the scene's adc_bailout
  // Where #include looks after the including file's folder and the current folder, in order
  // (--library-path); then the standard include files of POV-Ray, when `standard_includes`.
  std::vector<std::filesystem::path> library_paths;
  bool standard_includes = true;
  // Where #fopen may write (the output image's folder) and further folders it may read from or
  // write to (--allow-io); it may always read the scene's folder and the library paths.
  std::filesystem::path output_folder = ".";
  std::vector<std::filesystem::path> allow_io;
  // The built-in identifiers of the command line.
  int image_width = 512;
  int image_height = 512;
  double clock = 0;
  bool clock_on = false;
  double clock_delta = 0;
  double initial_clock = 0, final_clock = 0;
  int frame_number = 0, initial_frame = 0, final_frame = 0;
  // Where #debug writes (standard error when null).
  std::ostream* debug_stream = nullptr;
  // Set (from a signal handler) to stop a scene's loops; and a bound on their iterations in all
  // (0: none), which the fuzzer sets.
  const std::atomic<bool>* interrupted = nullptr;
  uint64_t max_loop_steps = 0;
  // Threads for lexing a large scene ahead of the reader: run_on_threads(n, task) runs task(0)
  // .. task(n - 1) at once, task(0) on the calling thread (trace::Workers::run). Unset, the
  // scene is lexed on the calling thread.
  unsigned threads = 1;
  std::function<void(int n, const std::function<void(int)>& task)> run_on_threads;
  size_t run_bytes = size_t{128} << 10;  // about how much text each lexed run holds
  // Expressions read again (in loops and macros) replay what they computed the first time
  // (lower/expr_trace.h); off, every one is read from its tokens (the tests compare the two).
  bool expression_cache = true;
};

struct CompileResult {
  std::optional<ir::Scene> scene;     // nothing when an error was reported
  bool unreadable = false;            // the scene file itself could not be read
  double read_seconds = 0;            // reading and lexing the files
  double interpret_seconds = 0;       // running the scene's statements into the IR
  uint64_t expressions_replayed = 0;  // by the expression cache
  // Every file the scene read (the scene, its includes, files it #read): an output image must
  // never replace one of them.
  std::vector<std::filesystem::path> inputs;
};

// Reads, interprets and lowers the scene at `path` ("-": standard input). Every error of the
// run is reported in `diags`.
CompileResult compile(const std::string& path, const CompileOptions& options, Diagnostics& diags);

// The same for a scene already in memory (tests, the fuzzer); `name` is its file name.
CompileResult compile_text(const std::string& name, std::string_view text, const CompileOptions& options,
                           Diagnostics& diags);

}  // namespace povc::lower
