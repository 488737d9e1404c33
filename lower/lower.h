// lower/: the semantic passes, from the AST as written to the render IR, in a fixed order:
// resolve names, evaluate expressions, apply defaults by --compat, build transforms, resolve
// the camera, compute world boxes, emit the IR. Errors are collected in Diagnostics.
#pragma once

#include <optional>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "trace/ir.h"

namespace povc::lower {

struct Options {
  ir::Compat compat = ir::Compat::Assignment;
  std::optional<int> max_depth;      // --max-depth overrides the scene's max_trace_level
  std::optional<double> min_weight;  // --min-weight overrides the scene's adc_bailout
};

// Returns the IR, or nothing when an error was reported (every error of the run is reported).
std::optional<ir::Scene> lower(const ast::Scene& scene, const Options& options, Diagnostics& diags);

}  // namespace povc::lower
