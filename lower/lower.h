// lower/: the semantic passes, from the AST as written to the render IR, in a fixed order:
// resolve names, evaluate expressions, apply defaults by --compat, build transforms, resolve
// the camera, compute world boxes, emit the IR. Errors are collected in Diagnostics.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "trace/ir.h"

namespace povc::lower {

struct Options {
  ir::Compat compat = ir::Compat::Assignment;
  std::optional<int> max_depth;      // --max-depth overrides the scene's max_trace_level
  std::optional<double> min_weight;  // --min-weight overrides the scene's adc_bailout
};

// Lowers a scene that arrives in runs of statements, in file order: a streamed parse frees each
// run's AST as soon as add() returns. begin(), add() for each run, finish(): the IR and the
// diagnostics are lower()'s on the whole scene, however the statements are cut into runs.
class Lowerer {
 public:
  Lowerer(const Options& options, Diagnostics& diags);
  ~Lowerer();
  Lowerer(const Lowerer&) = delete;
  Lowerer& operator=(const Lowerer&) = delete;

  // `objects` is how many object statements will come, or an estimate (better too many: the
  // arrays it sizes are never touched past their use); it sizes the IR's arrays.
  void begin(size_t objects);
  // Lowers the next statements. Nothing lowered refers to their AST once this returns.
  void add(std::span<const ast::Statement> statements);
  // Completes the IR. The diagnostics of every statement added go to diags here and not
  // before: a caller that meets a syntax error further on drops the Lowerer, and only the
  // syntax error is reported, as when a whole scene fails to parse.
  std::optional<ir::Scene> finish();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Returns the IR, or nothing when an error was reported (every error of the run is reported).
std::optional<ir::Scene> lower(const ast::Scene& scene, const Options& options, Diagnostics& diags);

}  // namespace povc::lower
