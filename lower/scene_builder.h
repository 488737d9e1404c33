// The IR as the interpreter's statements make it: objects in order (finishes shared), lights,
// the camera and the global settings, with the command line's overrides and the defaults of
// the rule set applied at the end.
#pragma once

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "lower/compile.h"
#include "lower/values.h"
#include "trace/ir.h"

namespace povc::lower {

using PatternIndex = std::unordered_map<const PatternValue*, uint32_t>;
// The IR of a pigment: its patterns appended to `patterns` (with `index`, each pattern value once).
ir::Pigment pigment_ir(const PigmentValue& pigment, std::vector<ir::Pattern>& patterns,
                       PatternIndex* index = nullptr);

class SceneBuilder {
 public:
  explicit SceneBuilder(const CompileOptions& options);
  ~SceneBuilder();
  SceneBuilder(const SceneBuilder&) = delete;
  SceneBuilder& operator=(const SceneBuilder&) = delete;

  // About how many objects will come: sizes the IR's array (more only cost a move).
  void reserve(size_t objects);
  // Returns the object's index; a `part` is a CSG node's child, traced only through the node.
  uint32_t add_object(const ObjectValue& object, bool part = false);
  // A CSG node over objects added before; `ior` is its medium's.
  // no_image, no_reflection, double_illuminate on an object already added.
  void set_flags(uint32_t index, uint8_t flags) { scene_.objects[index].flags = flags; }
  uint32_t add_csg(ir::Csg node, const TextureValue& texture, double ior, bool no_shadow, bool inverse, bool part,
                   const SourceRange& origin);
  // `object` is in the medium of `medium` (an object added before it).
  void share_medium(uint32_t object, uint32_t medium) { scene_.shared_media.emplace_back(object, medium); }
  void add_light(const ir::Light& light) { scene_.lights.push_back(light); }
  void set_camera(const ir::Camera& camera) { scene_.camera = camera; }
  void set_background(const Vec3& colour) { scene_.settings.background = colour; }
  void set_ambient_light(const Vec3& colour) { ambient_light_ = colour; }
  void set_max_trace_level(int n) { max_trace_level_ = n; }
  void add_fog(const ir::Fog& fog) { scene_.fogs.push_back(fog); }
  // global_settings { noise_generator N }: the patterns that do not choose their own.
  void set_noise_generator(int n) { noise_generator_ = n; }
  int noise_generator() const { return noise_generator_; }
  // global_settings { number_of_waves N }: the ripples and waves normals' sources.
  void set_number_of_waves(int n) { scene_.settings.number_of_waves = n; }
  void set_irid_wavelength(const Vec3& w) { scene_.settings.irid_wavelength = w; }
  void set_sky_sphere(const std::vector<PigmentValue>& pigments, const Mat4& to_local);
  void set_adc_bailout(double v) { adc_bailout_ = v; }
  void set_output_gamma(double v) { scene_.settings.output_gamma = v; }

  // The IR, every default and override applied.
  ir::Scene finish();

 private:
  class FinishTable;
  void intern_pending();
  // The IR of a pigment: its patterns appended to the scene's (each pattern value once).
  ir::Pigment intern_pigment(const PigmentValue& pigment);
  // The index of a texture's normal pattern in the scene's (each normal value once), or none.
  uint32_t intern_normal(const std::shared_ptr<const NormalValue>& normal);
  // The index in the scene's textures of a layered or patterned texture.
  uint32_t intern_texture(const TextureValue& texture);
  ir::TextureLayer intern_layer(const TextureValue& layer);
  std::unordered_map<const NormalValue*, uint32_t> normal_index_;
  std::vector<std::shared_ptr<const NormalValue>> normals_held_;  // keeps the keys alive
  PatternIndex pattern_index_;
  std::vector<std::shared_ptr<const PatternValue>> patterns_held_;  // keeps the keys alive

  const CompileOptions& options_;
  ir::Scene scene_;
  std::unique_ptr<FinishTable> finishes_;
  // The finishes of the last objects added, whose indices are not set yet (they are the last
  // pending_.size() objects): interned in batches.
  static constexpr size_t kPendingBatch = 1024;
  std::vector<ir::Finish> pending_;
  std::vector<uint32_t> tags_;
  std::optional<Vec3> ambient_light_;
  std::optional<int> max_trace_level_;
  std::optional<double> adc_bailout_;
  int noise_generator_ = 2;
};

// The render material of a finished object. The ior is a finish's POV-Ray 3.1 `ior` if given
// (POV-Ray 3.7 promotes it over the interior's), else the interior's, else 1.
ir::Material make_material(const TextureValue& texture, const InteriorValue& interior);

// Infinite shapes (plane, quadric) have no bounding box.
bool is_finite(const ir::Shape& shape);

}  // namespace povc::lower
