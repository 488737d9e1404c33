// The camera (SEMANTICS.md, Camera): its items are applied in a fixed order whatever order they
// are written in (right, direction, angle, up, sky, location, look_at), then its own transforms
// in written order.
#pragma once

#include <optional>
#include <vector>

#include "ast/diagnostics.h"
#include "lower/values.h"
#include "trace/ir.h"

namespace povc::lower {

// Resolves the camera; reports a degenerate camera (an error for a zero direction or look_at at
// the location, a warning for a sky parallel to the view, which keeps the old right).
std::optional<ir::Camera> resolve_camera(const CameraSpec& spec, Diagnostics& diags);

}  // namespace povc::lower
