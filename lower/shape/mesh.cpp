// mesh { triangle { A, B, C } smooth_triangle { A, NA, B, NB, C, NC } ... [inside_vector V] }
// and mesh2 { vertex_vectors { N, V... } [normal_vectors { N, V... }] [uv_vectors { N, UV... }]
// face_indices { N, <a, b, c>... } [normal_indices { N, <a, b, c>... }] [uv_indices { ... }]
// [inside_vector V] }, as POV-Ray 3.7 reads them: the parts in that order, degenerate triangles
// dropped (with a warning), vertex normals normalised. A texture on one triangle (mesh) and a
// texture_list (mesh2) are not read yet.
#include "trace/shape/mesh.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

using grammar::kw;

// Upper bound on a list's declared size, so that a bad count is an error rather than a huge
// allocation.
constexpr int kMaxListSize = 1 << 28;

// The stored vertices, each distinct point once (POV-Ray's vertex hash keeps one copy too).
struct VertexTable {
  std::vector<Vec3> points;
  std::unordered_map<uint64_t, std::vector<uint32_t>> by_hash;
  uint32_t add(const Vec3& v) {
    const glm::vec3 f(v);
    uint64_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      uint32_t bits;
      std::memcpy(&bits, &f[i], sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    std::vector<uint32_t>& bucket = by_hash[h];
    for (uint32_t k : bucket)
      if (glm::vec3(points[k]) == f) return k;
    bucket.push_back(static_cast<uint32_t>(points.size()));
    points.push_back(v);
    return bucket.back();
  }
};

// A block that povc does not read yet: passed over, the object left out.
void lacking(ShapeReader& r, const Tok& t, std::string feature) {
  r.unsupported(std::move(feature), t.range);
  r.in().skip();
  if (r.in().at_punct('{')) r.in().skip_balanced();
}

// The items after a mesh triangle's corners: uv_vectors (read, not used) and a texture.
void triangle_rest(ShapeReader& r, const Tok& open) {
  Interpreter& in = r.in();
  for (;;) {
    const Tok t = in.peek();
    if (t.is_punct('}')) {
      in.skip();
      return;
    }
    if (t.is_end()) in.fail_unclosed(open, "mesh triangle");
    if (t.is_kw(kw("uv_vectors"))) {
      in.skip();
      for (int k = 0; k < 3; ++k) r.uv("a uv vector of the triangle (a 2-D vector)");
      continue;
    }
    if (t.is_kw(kw("texture"))) {
      lacking(r, t, "a texture on one triangle of a mesh");
      continue;
    }
    in.fail(t.range, fmt::format("unexpected {} in a mesh's triangle", in.describe(t)),
            "a mesh's triangle takes its corners, then uv_vectors and a texture");
  }
}

std::optional<Vec3> read_inside_vector(ShapeReader& r) {
  if (!r.in().accept_kw(kw("inside_vector"))) return std::nullopt;
  const Tok at = r.peek();
  const Vec3 v = r.vec("the inside_vector (a vector)");
  if (v == Vec3(0.0) && !r.standin()) r.reject(at.range, "the inside_vector must not be zero");
  return v;
}

ir::ModelRef read_mesh(ShapeReader& r) {
  Interpreter& in = r.in();
  trace::MeshInput mesh;
  VertexTable vertices;
  VertexTable normals;
  int dropped = 0;
  for (;;) {
    const Tok t = in.peek();
    const bool smooth = t.is_kw(kw("smooth_triangle"));
    if (!smooth && !t.is_kw(kw("triangle"))) break;
    in.skip();
    const Tok open = in.open_block(t.text);
    Vec3 p[3], n[3];
    for (int i = 0; i < 3; ++i) {
      p[i] = r.vec({"a corner of the triangle (a vector)"});
      if (smooth) {
        const Tok nt = r.peek();
        n[i] = r.vec({"the normal at a corner of the smooth_triangle (a vector)"});
        if (n[i] == Vec3(0.0) && !r.standin()) r.reject(nt.range, "the normal of a smooth_triangle corner must not be zero");
      }
    }
    triangle_rest(r, open);
    if (trace::mesh_degenerate(p[0], p[1], p[2])) {
      ++dropped;
      continue;
    }
    trace::MeshFace f;
    for (int i = 0; i < 3; ++i) {
      f.p[i] = vertices.add(p[i]);
      if (smooth && n[i] != Vec3(0.0)) f.n[i] = static_cast<int32_t>(normals.add(glm::normalize(n[i])));
    }
    mesh.faces.push_back(f);
    mesh.written.push_back({p[0], p[1], p[2]});
  }
  mesh.inside_vector = read_inside_vector(r);
  if (dropped > 0)
    in.warning(r.keyword().range, fmt::format("{} degenerate triangle{} of this mesh {} dropped, as POV-Ray drops them",
                                             dropped, dropped == 1 ? "" : "s", dropped == 1 ? "is" : "are"));
  if (mesh.faces.empty() && !r.standin()) {
    r.reject(r.keyword().range, "this mesh has no triangles");
  }
  if (r.rejected() || r.standin()) return nullptr;
  mesh.vertices = std::move(vertices.points);
  mesh.normals = std::move(normals.points);
  return trace::make_mesh(std::move(mesh));
}

// `NAME { N, ITEM, ITEM ... }` of a mesh2: N, then N items read by `item`.
template <class F>
void read_list(ShapeReader& r, const char* name, F&& item) {
  Interpreter& in = r.in();
  const Tok open = in.open_block(name);
  const int n = r.count({"the number of items of {} (a whole number)", name}, 0, kMaxListSize);
  for (int k = 0; k < n; ++k) {
    if (in.at_punct('}'))
      in.fail(in.peek().range, fmt::format("{} says it has {} items but has {}", name, n, k),
              "the number before the items must be how many follow");
    item(k);
  }
  if (!in.at_punct('}'))
    in.fail(in.peek().range, fmt::format("{} says it has {} items but has more", name, n),
            "the number before the items must be how many follow");
  in.expect_closing('}', open, fmt::format("expected '}}' to close {}", name));
}

// Whether `t` starts a float rather than the next index vector.
bool starts_float(Interpreter& in, const Tok& t) {
  if (t.is(ast::TokenKind::Number) || t.is_punct('(')) return true;
  if (!t.is(ast::TokenKind::Identifier)) return false;
  const Symbol* s = in.symbols().find(t.text);
  return s && s->kind == Kind::Float;
}

// An index vector <a, b, c> of a mesh2, each below `limit`.
std::array<uint32_t, 3> read_indices(ShapeReader& r, const char* list, int limit, const char* of) {
  const Tok at = r.peek();
  const Vec3 v = r.vec({"an index vector of {} (<a, b, c>)", list});
  std::array<uint32_t, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const double x = v[i];
    if (!(x >= 0 && x < limit && x == std::floor(x))) {
      r.reject(at.range, fmt::format("index {} of {} is out of range: {} has {} items", x, list, of, limit));
      return {0, 0, 0};
    }
    out[static_cast<size_t>(i)] = static_cast<uint32_t>(x);
  }
  return out;
}

ir::ModelRef read_mesh2(ShapeReader& r) {
  Interpreter& in = r.in();
  trace::MeshInput mesh;
  mesh.mesh2 = true;
  if (!in.at_kw(kw("vertex_vectors")))
    in.fail_expected("expected 'vertex_vectors { N, <x, y, z>... }' first in the mesh2");
  in.skip();
  read_list(r, "vertex_vectors", [&](int) { mesh.vertices.push_back(r.vec("a vertex (a vector)")); });
  std::vector<Vec3> normals;
  if (in.accept_kw(kw("normal_vectors"))) {
    read_list(r, "normal_vectors", [&](int) {
      const Tok at = r.peek();
      const Vec3 n = r.vec("a normal (a vector)");
      if (n == Vec3(0.0) && !r.standin()) r.reject(at.range, "a normal of a mesh2 must not be zero");
      normals.push_back(n == Vec3(0.0) ? Vec3(0, 1, 0) : glm::normalize(n));
    });
  }
  int uv_count = 0;
  if (in.accept_kw(kw("uv_vectors"))) read_list(r, "uv_vectors", [&](int) {
      r.uv("a uv vector (a 2-D vector)");
      ++uv_count;
    });
  if (in.at_kw(kw("texture_list"))) lacking(r, in.peek(), "texture_list in a mesh2");
  if (!in.at_kw(kw("face_indices")))
    in.fail_expected("expected 'face_indices { N, <a, b, c>... }' in the mesh2");
  in.skip();
  std::vector<std::array<uint32_t, 3>> faces;
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  read_list(r, "face_indices", [&](int) {
    faces.push_back(read_indices(r, "face_indices", vertex_count, "vertex_vectors"));
    // A face's texture indices (into a texture_list): floats, where the next face is a vector.
    for (int k = 0; k < 3 && starts_float(in, in.peek()); ++k) r.flt("a texture index of the face (a float)");
  });
  std::vector<std::array<uint32_t, 3>> normal_faces;
  const int normal_count = static_cast<int>(normals.size());
  if (in.accept_kw(kw("normal_indices"))) {
    read_list(r, "normal_indices",
              [&](int) { normal_faces.push_back(read_indices(r, "normal_indices", normal_count, "normal_vectors")); });
    if (normal_faces.size() != faces.size() && !r.standin())
      r.reject(r.keyword().range, fmt::format("normal_indices has {} items but face_indices has {}",
                                              normal_faces.size(), faces.size()));
  } else if (!normals.empty()) {
    // Without normal_indices the face indices pick the normals too.
    if (normals.size() != mesh.vertices.size() && !r.standin())
      r.reject(r.keyword().range, "without normal_indices a mesh2 needs as many normal_vectors as vertex_vectors");
    normal_faces = faces;
  }
  if (in.accept_kw(kw("uv_indices")))
    read_list(r, "uv_indices", [&](int) { read_indices(r, "uv_indices", uv_count, "uv_vectors"); });
  mesh.inside_vector = read_inside_vector(r);
  if (r.rejected() || r.standin()) return nullptr;
  int dropped = 0;
  for (size_t k = 0; k < faces.size(); ++k) {
    const auto& f = faces[k];
    if (trace::mesh_degenerate(glm::dvec3(glm::vec3(mesh.vertices[f[0]])), glm::dvec3(glm::vec3(mesh.vertices[f[1]])),
                               glm::dvec3(glm::vec3(mesh.vertices[f[2]])))) {
      ++dropped;
      continue;
    }
    trace::MeshFace face;
    for (int i = 0; i < 3; ++i) {
      face.p[i] = f[static_cast<size_t>(i)];
      if (!normal_faces.empty()) face.n[i] = static_cast<int32_t>(normal_faces[k][static_cast<size_t>(i)]);
    }
    mesh.faces.push_back(face);
  }
  if (dropped > 0)
    in.warning(r.keyword().range, fmt::format("{} degenerate triangle{} of this mesh2 {} dropped, as POV-Ray drops them",
                                             dropped, dropped == 1 ? "" : "s", dropped == 1 ? "is" : "are"));
  if (mesh.faces.empty()) {
    r.reject(r.keyword().range, "this mesh2 has no triangles");
    return nullptr;
  }
  mesh.normals = std::move(normals);
  return trace::make_mesh(std::move(mesh));
}

}  // namespace

extern const ShapeSyntax kMeshSyntax{
    kw("mesh"), "a mesh is a list of triangles: mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } ... }", read_mesh};
extern const ShapeSyntax kMesh2Syntax{
    kw("mesh2"),
    "a mesh2 lists its vertices, then its faces: mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } "
    "face_indices { 1, <0, 1, 2> } }",
    read_mesh2};

}  // namespace povc::lower
