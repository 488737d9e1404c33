// Pigments, finishes, textures and interiors, with POV-Ray's modify-in-place semantics: a
// surface item modifies what the object has so far, items not written keep their values, and
// `pigment { NAME ... }` / `finish { NAME ... }` / `texture { NAME ... }` / `interior { NAME ... }`
// start from a copy of the declaration. Defaults are SEMANTICS.md's table.
#pragma once

#include <optional>

#include "ast/scene.h"
#include "lower/eval.h"
#include "lower/values.h"
#include "trace/ir.h"

namespace povc::lower {

// Each applies a block's items to `target` in written order; false when an error was reported
// (the items that could be evaluated are still applied).
bool apply_pigment(Evaluator& ev, const ast::Pigment& pigment, PigmentValue& target);
bool apply_finish(Evaluator& ev, const ast::Finish& finish, FinishValue& target);
bool apply_interior(Evaluator& ev, const ast::Interior& interior, InteriorValue& target);
// A texture{} block starts from the default texture (or its NAME), not from the object's.
bool apply_texture(Evaluator& ev, const ast::Texture& texture, TextureValue& target);

// A declaration's value, starting from the defaults.
std::optional<PigmentValue> eval_pigment(Evaluator& ev, const ast::Pigment& pigment);
std::optional<FinishValue> eval_finish(Evaluator& ev, const ast::Finish& finish);
std::optional<TextureValue> eval_texture(Evaluator& ev, const ast::Texture& texture);
std::optional<InteriorValue> eval_interior(Evaluator& ev, const ast::Interior& interior);

// The render material of a finished object. The ior is a finish's POV-Ray 3.1 `ior` if given
// (POV-Ray 3.7 promotes it over the interior's), else the interior's, else 1.
ir::Material make_material(const TextureValue& texture, const InteriorValue& interior);

}  // namespace povc::lower
