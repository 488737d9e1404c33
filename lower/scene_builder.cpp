// The IR half of lowering: objects in order with their finishes shared, and the settings.
#include "lower/scene_builder.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <vector>

#include "lower/transform.h"

namespace povc::lower {

// The finishes' deduplication: an open-addressing table of indices into the scene's finishes,
// keyed by the finishes' bits (+0 and -0 differ: harmless), with no allocation per finish.
// Each slot keeps the top 32 bits of its finish's hash, which also give its home slot: the
// table grows without hashing anything again.
//
// The table lists the first kMaxListed distinct finishes and then stops growing, so that it
// stays in a core's cache. Sharing finishes only saves memory, never changes the picture: a
// scene with more distinct finishes keeps a copy per object for those past the listed ones.
class SceneBuilder::FinishTable {
 public:
  static constexpr size_t kMaxListed = 4096;  // 8,192 slots of 8 bytes

  // What intern() looks `f` up by: its hash.
  static uint32_t tag_of(const ir::Finish& f) {
    Key key;
    key_of(f, key);
    return hash(key);
  }

  // Hints that the slot where `tag` starts its probe, then the finish listed there, are read
  // soon. Only hints: a table that grows in between moves the slots.
  void prefetch_slot(uint32_t tag) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[home(tag)]);
  }
  void prefetch_listed(uint32_t tag, const std::vector<ir::Finish>& finishes) const {
    if (slots_.empty()) return;
    const uint32_t index = slots_[home(tag)].index;
    if (index == kEmpty) return;
    const char* f = reinterpret_cast<const char*>(&finishes[index]);
    __builtin_prefetch(f);
    __builtin_prefetch(f + sizeof(ir::Finish) - 1);  // 112 bytes: two or three lines
  }

  // The index of `f` (whose tag_of() is `tag`) in `finishes`: that of a listed finish with the
  // same bits, else `f` appended (and listed, while there is room).
  uint32_t intern(const ir::Finish& f, uint32_t tag, std::vector<ir::Finish>& finishes) {
    const bool listing = listed_ < kMaxListed;
    if (listing && 2 * (listed_ + 1) > slots_.size()) grow();
    Key key;
    key_of(f, key);
    const size_t mask = slots_.size() - 1;
    for (size_t i = home(tag);; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.index == kEmpty) {
        const auto index = static_cast<uint32_t>(finishes.size());
        finishes.push_back(f);
        if (listing) {
          s = {index, tag};
          ++listed_;
        }
        return index;
      }
      if (s.tag == tag) {
        Key other;
        key_of(finishes[s.index], other);
        if (std::memcmp(&key, &other, sizeof key) == 0) return s.index;
      }
    }
  }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  using Key = std::array<double, 25>;
  struct Slot {
    uint32_t index = kEmpty;
    uint32_t tag = 0;
  };

  static void key_of(const ir::Finish& f, Key& k) {
    k = {f.ambient.x, f.ambient.y, f.ambient.z, f.diffuse,      f.brilliance,   f.phong,        f.phong_size,
         f.specular,  f.roughness, f.metallic,  f.reflection.x, f.reflection.y, f.reflection.z, f.ior,
         f.reflection_min.x, f.reflection_min.y, f.reflection_min.z, f.reflection_falloff,
         f.reflection_fresnel ? 1.0 : 0.0, f.reflection_exponent, f.reflection_metallic,
         f.conserve_energy ? 1.0 : 0.0, f.irid, f.irid_thickness, f.irid_turbulence};
  }

  static uint32_t hash(const Key& k) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the values' bits, then a final mix
    for (double d : k) {
      uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 32;
    return static_cast<uint32_t>(h >> 32);
  }

  size_t home(uint32_t tag) const { return static_cast<size_t>(tag) >> shift_; }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    const size_t size = old.empty() ? 64 : 2 * old.size();
    slots_.assign(size, Slot{});
    shift_ = 32 - std::countr_zero(size);
    const size_t mask = size - 1;
    for (const Slot& s : old) {
      if (s.index == kEmpty) continue;
      size_t i = home(s.tag);
      while (slots_[i].index != kEmpty) i = (i + 1) & mask;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  size_t listed_ = 0;
  int shift_ = 32;
};

SceneBuilder::SceneBuilder(const CompileOptions& options)
    : options_(options), finishes_(std::make_unique<FinishTable>()) {}

SceneBuilder::~SceneBuilder() = default;

void SceneBuilder::reserve(size_t objects) { scene_.objects.reserve(objects); }

uint32_t SceneBuilder::add_object(const ObjectValue& v, bool part) {
  const auto index = static_cast<uint32_t>(scene_.objects.size());
  ir::Object& out = scene_.objects.emplace_back();
  out.shape = v.shape;
  out.transform = to_ir(v.transform);
  if (const auto* model = std::get_if<ir::ModelRef>(&out.shape); model && *model && !out.transform->identity)
    if (ir::ModelRef placed = (*model)->placed(out.transform->to_world)) out.shape = std::move(placed);
  const ir::Material m = make_material(v.texture, v.interior);
  out.pigment = m;
  if (v.texture.pigment.pattern) out.pigment = intern_pigment(v.texture.pigment);
  if (v.texture.normal) out.normal = intern_normal(v.texture.normal);
  if (v.texture.pattern || v.texture.layered()) out.texture = intern_texture(v.texture);
  pending_.push_back(m);  // out.finish is set by intern_pending()
  if (pending_.size() == kPendingBatch) intern_pending();
  out.no_shadow = v.no_shadow;
  out.flags = v.flags;
  out.inverse = v.inverse;
  out.part = part;
  out.finite = is_finite(out.shape) && !v.inverse;
  out.origin = v.origin;
  return index;
}

uint32_t SceneBuilder::add_csg(ir::Csg node, const TextureValue& texture, double ior, bool no_shadow,
                               bool inverse, bool part, const SourceRange& origin) {
  const auto index = static_cast<uint32_t>(scene_.objects.size());
  ir::Object& out = scene_.objects.emplace_back();
  out.shape = std::move(node);
  ir::Material m = make_material(texture, InteriorValue{});
  m.ior = ior;
  out.pigment = m;
  if (texture.normal) out.normal = intern_normal(texture.normal);
  pending_.push_back(m);
  if (pending_.size() == kPendingBatch) intern_pending();
  out.no_shadow = no_shadow;
  out.inverse = inverse;
  out.part = part;
  out.origin = origin;
  // Reads the children's objects, which are all in place.
  out.finite = ir::is_bounded(ir::world_bounds(scene_, index));
  return index;
}

ir::Pigment pigment_ir(const PigmentValue& pigment, std::vector<ir::Pattern>& patterns, PatternIndex* index) {
  ir::Pigment out;
  const Colour& c = pigment.colour;
  out.color = c.rgb();
  out.filter = c.f;
  out.transmit = c.t;
  if (!pigment.pattern) return out;
  const PatternValue* key = pigment.pattern.get();
  if (index) {
    if (auto it = index->find(key); it != index->end()) {
      out.pattern = it->second;
      return out;
    }
  }
  ir::Pattern p = key->params;
  p.map.clear();
  for (const PatternMapValue& e : key->map) p.map.push_back({e.value, pigment_ir(e.pigment, patterns, index)});
  if (p.map.empty()) p.map.push_back({});
  out.pattern = static_cast<uint32_t>(patterns.size());
  patterns.push_back(std::move(p));
  if (index) index->emplace(key, out.pattern);
  return out;
}

ir::Pigment SceneBuilder::intern_pigment(const PigmentValue& pigment) {
  // The pattern values are kept alive, so that their addresses stay unique keys.
  if (pigment.pattern && !pattern_index_.contains(pigment.pattern.get())) patterns_held_.push_back(pigment.pattern);
  return pigment_ir(pigment, scene_.patterns, &pattern_index_);
}

uint32_t SceneBuilder::intern_normal(const std::shared_ptr<const NormalValue>& normal) {
  if (!normal->has_pattern) return ir::kNoNormal;  // #default's normal before a pattern is named
  if (auto it = normal_index_.find(normal.get()); it != normal_index_.end()) return it->second;
  ir::Normal n = normal->params;
  for (const NormalValue::Entry& e : normal->map) n.normal_map.push_back({e.value, intern_normal(e.normal)});
  // Normals go into pattern space by the inverse transpose of the point's map, and back by its
  // transpose.
  const glm::dmat3 linear(n.pattern.to_pattern);
  n.normal_to_world = glm::transpose(linear);
  n.normal_to_pattern = glm::inverse(n.normal_to_world);
  const auto index = static_cast<uint32_t>(scene_.normals.size());
  scene_.normals.push_back(std::move(n));
  normal_index_.emplace(normal.get(), index);
  normals_held_.push_back(normal);
  return index;
}

ir::TextureLayer SceneBuilder::intern_layer(const TextureValue& layer) {
  ir::TextureLayer out;
  out.pigment = intern_pigment(layer.pigment);
  if (layer.normal) out.normal = intern_normal(layer.normal);
  const ir::Finish f = make_material(layer, InteriorValue{});
  out.finish = finishes_->intern(f, FinishTable::tag_of(f), scene_.finishes);
  return out;
}

uint32_t SceneBuilder::intern_texture(const TextureValue& texture) {
  ir::Texture t;
  if (texture.pattern) {
    const TexturePatternValue& pv = *texture.pattern;
    ir::Pattern p = pv.params;
    p.map.clear();
    for (const TexturePatternValue::Entry& e : pv.map) {
      p.map.push_back({e.value, {}});
      t.entries.push_back(intern_texture(e.texture));
    }
    // An entry's normals go into the pattern's space as a normal pattern's do (intern_normal),
    // through the linear part of its transforms, the warps' among them.
    glm::dmat3 linear(p.to_pattern);
    for (const ir::Warp& w : p.warps)
      if (w.kind == ir::WarpKind::Transform) linear = glm::dmat3(w.to_local) * linear;
    t.normal_to_world = glm::transpose(linear);
    t.normal_to_pattern = glm::inverse(t.normal_to_world);
    t.pattern.push_back(std::move(p));
  } else {
    t.layers.push_back(intern_layer(texture));
    if (texture.under)
      for (const TextureValue& layer : *texture.under) t.layers.push_back(intern_layer(layer));
  }
  const auto index = static_cast<uint32_t>(scene_.textures.size());
  scene_.textures.push_back(std::move(t));
  return index;
}

void SceneBuilder::set_sky_sphere(const std::vector<PigmentValue>& pigments, const Mat4& to_local) {
  scene_.sky.pigments.clear();
  for (const PigmentValue& p : pigments) scene_.sky.pigments.push_back(intern_pigment(p));
  scene_.sky.to_local = to_local;
}

// The pending objects' finishes, shared: each is looked up in the table by its hash, in a batch,
// with each slot's and finish's cache lines asked for some lookups ahead, so that the misses
// of a large scene overlap. The finishes are listed in object order, as one at a time would
// list them.
void SceneBuilder::intern_pending() {
  const size_t n = pending_.size();
  tags_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    tags_[i] = FinishTable::tag_of(pending_[i]);
    finishes_->prefetch_slot(tags_[i]);
  }
  constexpr size_t kAhead = 8;
  ir::Object* objects = scene_.objects.data() + (scene_.objects.size() - n);
  for (size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) finishes_->prefetch_listed(tags_[i + kAhead], scene_.finishes);
    objects[i].finish = finishes_->intern(pending_[i], tags_[i], scene_.finishes);
  }
  pending_.clear();
}

ir::Scene SceneBuilder::finish() {
  intern_pending();
  for (ir::Pattern& p : scene_.patterns)
    if (p.noise_generator == 0) p.noise_generator = noise_generator_;
  for (ir::Fog& f : scene_.fogs)
    if (f.noise_generator == 0) f.noise_generator = noise_generator_;
  for (ir::Normal& n : scene_.normals)
    if (n.pattern.noise_generator == 0) n.pattern.noise_generator = noise_generator_;
  for (ir::Texture& t : scene_.textures)
    for (ir::Pattern& p : t.pattern)
      if (p.noise_generator == 0) p.noise_generator = noise_generator_;
  ir::Settings& s = scene_.settings;
  s.noise_generator = noise_generator_;
  s.compat = options_.compat;
  if (ambient_light_) {
    s.ambient_light = *ambient_light_;
  } else {
    s.ambient_light = options_.compat == ir::Compat::Povray37 ? Vec3(1.0) : Vec3(0.0);
  }
  s.max_depth = options_.max_depth.value_or(max_trace_level_.value_or(5));
  s.min_weight = options_.min_weight.value_or(adc_bailout_.value_or(1.0 / 255.0));
  return std::move(scene_);
}

ir::Material make_material(const TextureValue& texture, const InteriorValue& interior) {
  ir::Material m;
  const Colour& c = texture.pigment.colour;
  m.color = c.rgb();
  m.filter = c.f;
  m.transmit = c.t;
  static_cast<ir::FinishItems&>(m) = texture.finish;
  m.ior = texture.finish.ior3_1 ? *texture.finish.ior3_1 : interior.ior.value_or(1.0);
  return m;
}

bool is_finite(const ir::Shape& shape) {
  if (const auto* m = std::get_if<ir::ModelRef>(&shape)) return ir::is_bounded((*m)->bounds());
  return !std::holds_alternative<ir::Plane>(shape) && !std::holds_alternative<ir::Quadric>(shape) &&
         !std::holds_alternative<ir::Csg>(shape);
}

}  // namespace povc::lower
