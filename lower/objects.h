// Objects: each shape's parameters evaluated and checked, then the modifiers applied in written
// order. `object { NAME ... }` copies the declared object (its own transforms first, then the new
// ones; new surface items modify a copy of its surface); `object { OBJECT ... }` the same.
#pragma once

#include <optional>

#include "ast/scene.h"
#include "lower/eval.h"
#include "lower/values.h"
#include "trace/ir.h"

namespace povc::lower {

// What an object evaluates to: the object, or nothing when an error was reported, or a
// degenerate triangle that POV-Ray drops with a warning (`dropped`).
struct ObjectResult {
  std::optional<ObjectValue> object;
  bool dropped = false;
};

ObjectResult eval_object(Evaluator& ev, const ast::Object& object);

// The same, evaluated straight into `out`, which must hold a default ObjectValue on entry (no
// copies of the object on the way). `out` is meaningful only for ObjectStatus::Ok.
enum class ObjectStatus { Ok, Failed, Dropped };
ObjectStatus eval_object_into(Evaluator& ev, const ast::Object& object, ObjectValue& out);

// Infinite shapes (plane, quadric) have no bounding box.
bool is_finite(const ir::Shape& shape);

}  // namespace povc::lower
