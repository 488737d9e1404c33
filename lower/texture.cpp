// Textures as values: moved with what they are on, layered over one another (lower/values.h).
#include <memory>
#include <vector>

#include "lower/values.h"

namespace povc::lower {

void transform_texture(TextureValue& texture, const Mat4& to_local) {
  if (texture.layered()) {
    auto layers = std::make_shared<std::vector<TextureValue>>(*texture.under);
    for (TextureValue& layer : *layers) transform_texture(layer, to_local);
    texture.under = std::move(layers);
  }
  if (texture.pattern) {
    auto moved = std::make_shared<TexturePatternValue>(*texture.pattern);
    moved->params.to_pattern = moved->params.to_pattern * to_local;
    moved->params.identity = false;
    texture.pattern = std::move(moved);
    return;
  }
  transform_pigment(texture.pigment, to_local);
  if (!texture.normal) return;
  auto moved = std::make_shared<NormalValue>(*texture.normal);
  moved->params.pattern.to_pattern = moved->params.pattern.to_pattern * to_local;
  moved->params.pattern.identity = false;
  texture.normal = std::move(moved);
}

namespace {

bool layer_may_transmit(const TextureValue& layer) {
  if (!layer.pattern) return pigment_may_transmit(layer.pigment);
  for (const TexturePatternValue::Entry& e : layer.pattern->map)
    if (texture_may_transmit(e.texture)) return true;
  return false;
}

}  // namespace

bool texture_may_transmit(const TextureValue& texture) {
  if (!layer_may_transmit(texture)) return false;
  if (texture.under)
    for (const TextureValue& layer : *texture.under)
      if (!layer_may_transmit(layer)) return false;
  return true;
}

TextureValue layer_over(TextureValue top, const TextureValue& below) {
  if (!texture_may_transmit(top)) return top;
  auto layers = std::make_shared<std::vector<TextureValue>>();
  if (top.under) *layers = *top.under;
  TextureValue first = below;
  first.under = nullptr;
  layers->push_back(std::move(first));
  if (below.under) layers->insert(layers->end(), below.under->begin(), below.under->end());
  top.under = std::move(layers);
  return top;
}

}  // namespace povc::lower
