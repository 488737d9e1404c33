// Transforms: translate, rotate, scale and matrix, composed in the order written, each kept with
// its exact inverse. POV-Ray's convention: x right, y up, z into the screen; `rotate <a,b,c>`
// rotates about x by a, then y by b, then z by c (degrees), and `rotate z*90` maps +x to +y.
#pragma once

#include <array>
#include <optional>

#include "lower/values.h"
#include "trace/ir.h"

namespace povc::lower {

Xform translation(const Vec3& t);
Xform rotation(const Vec3& degrees);
Xform scaling(const Vec3& s);  // every component must be non-zero
// `matrix <m00, m01, m02, m10, ..., m32>`: x' = x m00 + y m10 + z m20 + m30, and so on.
// Nothing when the matrix is singular.
std::optional<Xform> from_matrix(const std::array<double, 12>& m);

// `first`, then `second`.
Xform then(const Xform& first, const Xform& second);

ir::Transform to_ir(const Xform& x);

Vec3 transform_point(const Mat4& m, const Vec3& p);
Vec3 transform_direction(const Mat4& m, const Vec3& d);

}  // namespace povc::lower
