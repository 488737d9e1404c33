#include "trace/texture.h"

#include "trace/lighting.h"
#include "trace/pattern.h"

namespace povc::trace {

TextureBlend texture_blend(const ir::Pattern& pattern, double v) {
  const std::vector<ir::PatternMapEntry>& map = pattern.map;
  TextureBlend out;
  if (map.empty()) return out;
  if (v >= map.back().value) {
    out.a = out.b = map.size() - 1;
    return out;
  }
  size_t next = 0;
  while (v > map[next].value) ++next;
  out.a = out.b = next;
  if (next == 0 || v == map[next].value) return out;
  // POV-Ray weighs the upper entry by where v lies between the two, the lower by the rest.
  out.a = next - 1;
  out.wb = (v - map[next - 1].value) / (map[next].value - map[next - 1].value);
  return out;
}

Vec3 texture_filter(const ir::Scene& scene, uint32_t index, const Vec3& q) {
  if (index >= scene.textures.size()) return Vec3(0.0);
  const ir::Texture& tex = scene.textures[index];
  if (tex.pattern.empty()) {
    Vec3 fil(1.0);
    for (const ir::TextureLayer& layer : tex.layers) fil *= filter_colour(evaluate_pigment(scene, layer.pigment, q));
    return fil;
  }
  const ir::Pattern& p = tex.pattern.front();
  const Vec3 pq = pattern_point(p, q);
  if (p.kind == ir::PatternKind::Average) {
    Vec3 sum(0.0);
    double total = 0;
    for (size_t i = 0; i < tex.entries.size(); ++i) {
      sum += texture_filter(scene, tex.entries[i], pq) * p.map[i].value;
      total += p.map[i].value;
    }
    return sum / total;
  }
  const TextureBlend b = texture_blend(p, pattern_value(p, pq));
  const Vec3 fb = texture_filter(scene, tex.entries[b.b], pq);
  if (b.a == b.b) return fb;
  return b.wb * fb + (1.0 - b.wb) * texture_filter(scene, tex.entries[b.a], pq);
}

bool texture_may_transmit(const ir::Scene& scene, uint32_t index) {
  if (index >= scene.textures.size()) return false;
  const ir::Texture& tex = scene.textures[index];
  if (tex.pattern.empty()) {
    for (const ir::TextureLayer& layer : tex.layers)
      if (!may_transmit(scene, layer.pigment)) return false;
    return !tex.layers.empty();
  }
  for (uint32_t e : tex.entries)
    if (texture_may_transmit(scene, e)) return true;
  return false;
}

}  // namespace povc::trace
