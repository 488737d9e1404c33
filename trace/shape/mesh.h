// mesh and mesh2: triangles over shared vertices, as POV-Ray 3.7 keeps them (vertices and
// normals in single precision, each triangle's plane and smoothing frame made once), intersected
// in the mesh's own space through a tree of their boxes. Inside, with an inside_vector, where a
// ray from the point along it crosses the triangles an odd number of times; else never.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

struct MeshFace {
  uint32_t p[3];               // vertices
  int32_t n[3] = {-1, -1, -1};  // vertex normals, for a smooth triangle
};

struct MeshInput {
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;  // unit
  std::vector<MeshFace> faces;  // none degenerate (the reader drops those)
  // mesh (true) computes each plane from the vertices as written, mesh2 from the stored ones, as
  // POV-Ray does.
  std::vector<std::array<Vec3, 3>> written;  // mesh: the corners as written, per face
  std::optional<Vec3> inside_vector;
  bool mesh2 = false;
};

ir::ModelRef make_mesh(MeshInput input);

// Whether POV-Ray's mesh drops a triangle with these corners (its cross product is zero).
bool mesh_degenerate(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace povc::trace
