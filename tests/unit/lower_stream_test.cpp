// Streamed lowering: a scene parsed in runs, each run lowered and freed before the next is
// lowered, must give the IR and the diagnostics (every byte of them, in order) of the whole AST
// lowered at once: declarations used across runs, warnings and errors in many runs, names
// declared in a later run, syntax errors late in the file, the "too many errors" cut-off.
#include <doctest/doctest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ast/chunk_cache.h"
#include "grammar/parser.h"
#include "lower/lower.h"
#include "trace/parallel.h"

using namespace povc;

namespace {

struct Outcome {
  bool ok = false;
  std::string ir;           // ir::dump of the scene, when there is one
  std::string diagnostics;  // printed, as povc prints them
  size_t runs = 0;          // how many runs were lowered (streamed only)
};

std::string print(const Diagnostics& diags) {
  std::ostringstream out;
  diags.print(out);
  return out.str();
}

Outcome whole(const std::string& text, const lower::Options& options, bool werror = false) {
  Diagnostics diags;
  diags.set_werror(werror);
  auto file = std::make_shared<const SourceFile>("scene.pov", text);
  Outcome out;
  if (auto ast = grammar::parse(file, diags, 1)) {
    if (auto ir = lower::lower(*ast, options, diags)) {
      out.ok = true;
      out.ir = ir::dump(*ir);
    }
  }
  out.diagnostics = print(diags);
  return out;
}

// The stream's options; with `lent`, its threads are those of `lent` (as povc lends its own),
// and `lent_calls` counts the rounds they were lent for.
grammar::StreamOptions stream_options(unsigned threads, size_t run_bytes, trace::Workers* lent = nullptr,
                                      int* lent_calls = nullptr) {
  grammar::StreamOptions o;
  o.threads = threads;
  o.run_bytes = run_bytes;
  if (lent) {
    o.run_on_threads = [lent, lent_calls](int n, const std::function<void(int)>& task) {
      if (lent_calls) ++*lent_calls;
      lent->run(n, task);
    };
  }
  return o;
}

Outcome streamed(const std::string& text, const lower::Options& options, unsigned threads, size_t run_bytes,
                 bool werror = false, bool lend = false) {
  Diagnostics diags;
  diags.set_werror(werror);
  auto file = std::make_shared<const SourceFile>("scene.pov", text);
  Outcome out;
  lower::Lowerer lowerer(options, diags);
  lowerer.begin(text.size() / 64 + 16);  // an estimate, as povc makes it
  std::optional<trace::Workers> workers;
  int lent_calls = 0;
  if (lend) workers.emplace(static_cast<int>(threads));
  const bool parsed = grammar::parse_streamed(
      file, diags,
      [&](std::span<const ast::Statement> run) {
        ++out.runs;
        lowerer.add(run);
      },
      stream_options(threads, run_bytes, workers ? &*workers : nullptr, &lent_calls));
  // Lent threads are used whenever the stream has more than one thread and more than one run.
  if (lend) CHECK(lent_calls == (threads > 1 && text.size() > run_bytes ? 1 : 0));
  if (parsed) {
    if (auto ir = lowerer.finish()) {
      out.ok = true;
      out.ir = ir::dump(*ir);
    }
  }
  out.diagnostics = print(diags);
  return out;
}

// Streams `text` with several thread counts and checks each result against the whole AST's.
// Returns the whole AST's outcome and the smallest number of runs seen.
std::pair<Outcome, size_t> check_same(const std::string& text, const lower::Options& options,
                                      size_t run_bytes, bool werror = false) {
  const Outcome reference = whole(text, options, werror);
  size_t runs = SIZE_MAX;
  for (unsigned threads : {1u, 2u, 4u}) {
    for (bool lend : {false, true}) {
      CAPTURE(threads);
      CAPTURE(lend);
      const Outcome s = streamed(text, options, threads, run_bytes, werror, lend);
      CHECK(s.ok == reference.ok);
      CHECK(s.ir == reference.ir);
      CHECK(s.diagnostics == reference.diagnostics);
      runs = std::min(runs, s.runs);
    }
  }
  return {reference, runs};
}

// The common declarations, then `blocks` blocks of about 400 bytes that use them and declare
// names of their own (a few used many blocks later).
std::string scene(int blocks, std::string (*extra_every_block)(int) = nullptr) {
  std::string s =
      "#version 3.7;\n"
      "global_settings { max_trace_level 7 }\n"
      "camera { location <0, 2, -10> look_at 0 }\n"
      "light_source { <10, 20, -10> color rgb 1 }\n"
      "#declare P_Common = pigment { color rgb <0.8, 0.2, 0.1> }\n"
      "#declare F_Common = finish { phong 0.5 reflection 0.1 }\n"
      "#declare T_0 = texture { pigment { rgb 1 } }\n"
      "#declare T_1 = texture { pigment { rgb <0, 1, 0> } finish { F_Common } }\n"
      "#declare T_2 = texture { T_1 finish { ambient 0.3 } }\n"
      "#declare O_Common = sphere { 0, 0.25 pigment { P_Common } }\n";
  for (int i = 0; i < blocks; ++i) {
    const std::string n = std::to_string(i);
    s += "#declare Size_" + std::to_string(i % 50) + " = " + std::to_string(0.5 + (i % 7) * 0.1) + ";\n";
    s += "sphere { <" + n + ", 0, 1>, Size_" + std::to_string(i % 50) +
         " pigment { P_Common } finish { F_Common } }\n";
    s += "box { <" + n + ", 0, 0>, <" + n + " + 1, 1, 1> texture { T_" + std::to_string(i % 3) +
         " } translate y*" + std::to_string(i % 5) + " }\n";
    s += "object { O_Common translate x*" + n + " }\n";
    s += "cylinder { 0, y, 0.2 open pigment { rgbf <1, 1, 1, 0.5> } translate <" + n + ", 0, 2> }\n";
    s += "cone { 0, 1, y*2, 0 pigment { rgb Size_" + std::to_string(i % 50) + " } rotate y*" + n + " }\n";
    if (extra_every_block) s += extra_every_block(i);
  }
  return s;
}

lower::Options povray37() {
  lower::Options o;
  o.compat = ir::Compat::Povray37;
  return o;
}

// Warnings and errors of many kinds, spread over the scene so that many runs have some.
std::string slips(int i) {
  const std::string n = std::to_string(i);
  std::string s;
  if (i % 97 == 5) s += "sphere { 0, Undeclared_" + n + " }\n";        // undeclared, no suggestion
  if (i % 89 == 7) s += "sphere { 0, Sise_1 }\n";                      // did you mean 'Size_1'?
  if (i % 83 == 3 && i < 300) s += "sphere { 0, Later_" + n + " }\n";  // declared 150 blocks on
  if (i >= 150 && (i - 150) % 83 == 3) s += "#declare Later_" + std::to_string(i - 150) + " = 2;\n";
  if (i % 61 == 11) s += "light_source { <0, 10, 0> }\n";  // black in povray37: a warning
  if (i % 53 == 13) s += "camera { location <0, 1, -" + n + "> look_at 0 }\n";  // replaces an earlier one
  if (i % 47 == 17) s += "sphere { 0, P_Common }\n";                  // a pigment where a float goes
  if (i % 43 == 19) s += "sphere { <1, 2>, 1 }\n";                    // a 2-vector: a warning
  if (i % 41 == 23) s += "box { 0, 1 / (" + n + " - " + n + ") }\n";  // division by zero
  if (i % 37 == 29) s += "global_settings { assumed_gamma 2.2 }\n";   // a warning
  if (i == 200) s += "#declare Size_3 = pigment { rgb 1 }\nsphere { 0, Size_3 }\n";  // now a pigment
  return s;
}

constexpr size_t kSmallRuns = 4 << 10;  // a few dozen runs in a scene of a few hundred blocks

}  // namespace

TEST_CASE("streamed lowering: the same IR as the whole AST, in many runs") {
  const std::string text = scene(400);
  const auto [reference, runs] = check_same(text, povray37(), kSmallRuns);
  CHECK(reference.ok);
  CHECK(reference.diagnostics.empty());
  CHECK(reference.ir.find("objects 2000") != std::string::npos);
  CHECK(runs >= 20);
}

TEST_CASE("streamed lowering: warnings and errors in many runs are reported alike") {
  const std::string text = scene(400, slips);
  const auto [reference, runs] = check_same(text, povray37(), kSmallRuns);
  CHECK_FALSE(reference.ok);
  CHECK(runs >= 20);
  // The slips are there, in runs far apart, and a use points at its declaration in a later run.
  CHECK(reference.diagnostics.find("undeclared identifier 'Undeclared_5'") != std::string::npos);
  CHECK(reference.diagnostics.find("undeclared identifier 'Undeclared_393'") != std::string::npos);
  CHECK(reference.diagnostics.find("did you mean 'Size_1'?") != std::string::npos);
  CHECK(reference.diagnostics.find("'Later_3' is declared here, after its use") != std::string::npos);
  CHECK(reference.diagnostics.find("'Later_169' is declared here, after its use") != std::string::npos);
  CHECK(reference.diagnostics.find("this camera replaces the earlier one") != std::string::npos);
  CHECK(reference.diagnostics.find("has no colour") != std::string::npos);
  CHECK(reference.diagnostics.find("but 'Size_3' is a pigment") != std::string::npos);
  CHECK(reference.diagnostics.find("warning:") != std::string::npos);
}

TEST_CASE("streamed lowering: warnings only give the same IR, and the same errors under werror") {
  auto warnings_only = [](int i) {
    std::string s;
    if (i % 61 == 11) s += "light_source { <0, 10, 0> }\n";
    if (i % 43 == 19) s += "sphere { <1, 2>, 1 }\n";
    return s;
  };
  const std::string text = scene(300, warnings_only);
  const auto [reference, runs] = check_same(text, povray37(), kSmallRuns);
  CHECK(reference.ok);
  CHECK(reference.diagnostics.find("warning:") != std::string::npos);
  CHECK(runs >= 15);
  const auto [strict, strict_runs] = check_same(text, povray37(), kSmallRuns, true);
  CHECK_FALSE(strict.ok);
  CHECK(strict.diagnostics.find("warning:") == std::string::npos);
}

TEST_CASE("streamed lowering: a syntax error in the last run reports only the parse's errors") {
  // Lowering errors early on (they must not appear), a number too large half-way, a slip at
  // the very end.
  const std::string text = "sphere { 0, Nope }\n" + scene(300, slips) + "#declare Huge = 1e999;\n" +
                           scene(100) + "sphere { <0, 0, 0> 1 }\n";
  const auto [reference, runs] = check_same(text, povray37(), kSmallRuns);
  CHECK_FALSE(reference.ok);
  CHECK(reference.diagnostics.find("does not fit in a double") != std::string::npos);
  CHECK(reference.diagnostics.find("expected ',' between the center and the radius of a sphere") !=
        std::string::npos);
  CHECK(reference.diagnostics.find("undeclared") == std::string::npos);
  CHECK(runs >= 20);  // the runs before the bad number were lowered, then dropped

  // A syntax error half-way: nothing after it is reported, though later runs were parsed.
  const std::string middle = scene(200) + "sphere { 0 1 }\n" + scene(200) + "#declare Huge = 1e999;\n";
  const Outcome stopped = check_same(middle, {}, kSmallRuns).first;
  CHECK(stopped.diagnostics.find("between the center and the radius") != std::string::npos);
  CHECK(stopped.diagnostics.find("does not fit in a double") == std::string::npos);
}

TEST_CASE("streamed lowering: late brace errors stop the cutting and are reported alike") {
  // A '}' too many three quarters in: the text after the last good cut is one run.
  const std::string text = scene(300) + "}\n" + scene(100);
  CHECK_FALSE(check_same(text, {}, kSmallRuns).first.ok);
  // A block never closed: the error is at the end of the file, with a note at its '{'.
  const std::string open = scene(300) + "box { 0, 1 pigment { rgb 1 }\n" + scene(20);
  const Outcome reference = check_same(open, {}, kSmallRuns).first;
  CHECK(reference.diagnostics.find("the box was opened here") != std::string::npos);
}

TEST_CASE("streamed lowering: the too-many-errors cut-off falls at the same statement") {
  // 1500 undeclared names over the whole scene; one of the first is declared after the cut-off,
  // and its note must still appear.
  std::string text = "sphere { 0, Late_Name }\n";
  for (int i = 0; i < 1500; ++i)
    text += "sphere { <" + std::to_string(i) + ", 0, 0>, Missing_" + std::to_string(i) + " }\n";
  text += "#declare Late_Name = 1;\n";
  const auto [reference, runs] = check_same(text, {}, kSmallRuns);
  CHECK_FALSE(reference.ok);
  CHECK(reference.diagnostics.find("too many errors (1024); stopping here") != std::string::npos);
  CHECK(reference.diagnostics.find("'Late_Name' is declared here, after its use") != std::string::npos);
  CHECK(reference.diagnostics.find("Missing_1499") == std::string::npos);
  CHECK(runs >= 5);
}

TEST_CASE("streamed lowering: the default run size on all cores, and the memory given back") {
  const std::string text = scene(8000, slips);  // about 3 MB: several default runs
  const Outcome reference = whole(text, povray37());
  const Outcome s = streamed(text, povray37(), 0, grammar::StreamOptions{}.run_bytes);
  const Outcome lent = streamed(text, povray37(), 2, grammar::StreamOptions{}.run_bytes, false, true);
  CHECK(lent.ir == reference.ir);
  CHECK(lent.diagnostics == reference.diagnostics);
  CHECK(s.runs >= 4);
  CHECK(s.ok == reference.ok);
  CHECK(s.ir == reference.ir);
  CHECK(s.diagnostics == reference.diagnostics);
  // Every run's arena was released and its chunks returned once the stream ended.
  CHECK(ast::recycled_chunk_count() == 0);
}

TEST_CASE("streamed lowering: a consumer that throws stops the stream, and the exception comes out") {
  const std::string text = scene(400);
  for (unsigned threads : {1u, 2u, 4u}) {
    for (bool lend : {false, true}) {
      CAPTURE(threads);
      CAPTURE(lend);
      Diagnostics diags;
      auto file = std::make_shared<const SourceFile>("scene.pov", text);
      size_t runs = 0;
      std::optional<trace::Workers> workers;
      if (lend) workers.emplace(static_cast<int>(threads));
      CHECK_THROWS_AS(grammar::parse_streamed(
                          file, diags,
                          [&](std::span<const ast::Statement>) {
                            if (++runs == 3) throw std::bad_alloc();
                          },
                          stream_options(threads, kSmallRuns, workers ? &*workers : nullptr)),
                      std::bad_alloc);
      CHECK(runs == 3);  // nothing handed on after the failure
      CHECK(ast::recycled_chunk_count() == 0);
      if (workers) {
        // The lent threads are free again: another round runs on all of them.
        std::vector<int> ran(static_cast<size_t>(workers->size()), 0);
        workers->run(workers->size(), [&](int k) { ran[static_cast<size_t>(k)] = 1; });
        CHECK(std::count(ran.begin(), ran.end(), 1) == workers->size());
      }
    }
  }
}
