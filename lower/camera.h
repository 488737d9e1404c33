// The camera (SEMANTICS.md, Camera): its items are applied in a fixed order whatever order they
// are written in (right, direction, angle, up, sky, location, look_at), then its own transforms
// in written order.
#pragma once

#include <optional>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "lower/eval.h"
#include "lower/values.h"
#include "trace/ir.h"

namespace povc::lower {

template <class T>
struct Located {
  T value{};
  SourceRange range;
};

// A camera's items, evaluated; the last of each kind written.
struct CameraSpec {
  SourceRange range;  // the whole camera statement
  std::optional<Located<Vec3>> location, look_at, up, right, direction, sky;
  std::optional<Located<double>> angle;
  std::vector<Xform> transforms;
};

// Evaluates a camera statement's items; nothing when one of them has an error.
std::optional<CameraSpec> eval_camera(Evaluator& ev, const ast::Camera& camera);

// Resolves the camera; reports a degenerate camera (an error for a zero direction or look_at at
// the location, a warning for a sky parallel to the view, which keeps the old right).
std::optional<ir::Camera> resolve_camera(const CameraSpec& spec, Diagnostics& diags);

}  // namespace povc::lower
