// Shading a layered or patterned texture (ir::Texture) as POV-Ray 3.7 does (its trace.cpp,
// ComputeOneTextureColour and ComputeLightedTexture):
// - a texture pattern shades the one or two entries its value picks, each completely (lights,
//   reflection, transmission), at the pattern's point, and blends the colours;
// - layers are lit from the top down, each with its own pigment, finish and normal, and each
//   seen through the filter colour (P.rgb * f + t) of the layers above it, until what still shows
//   through is below the weight threshold; the transmitted ray goes through all of them (their
//   filter colours multiplied) and bends by the top layer's normal; each layer reflects by its own
//   normal and finish, unfiltered, with the weight of what showed through to it.
// A single-layer object never comes here: Tracer::shade keeps its own faster path.
#include <algorithm>
#include <cmath>
#include <vector>

#include "trace/light.h"
#include "trace/lighting.h"
#include "trace/normal.h"
#include "trace/pattern.h"
#include "trace/refraction.h"
#include "trace/texture.h"
#include "trace/tracer.h"

namespace povc::trace {

namespace {

bool is_black(const Vec3& c) {
  return std::abs(c.x) <= kEpsilon && std::abs(c.y) <= kEpsilon && std::abs(c.z) <= kEpsilon;
}

const ir::Finish& finish_at(const ir::Scene& scene, uint32_t index) {
  static const ir::Finish kDefault;
  return index < scene.finishes.size() ? scene.finishes[index] : kDefault;
}

// A layer's mirror ray, kept until every layer is lit (POV-Ray traces them last).
struct Mirror {
  Vec3 normal;
  Reflectivity reflection;  // its weight already the ray's
  const ir::Finish* finish;
  bool tilted;
};

}  // namespace

// What is the same for every layer and entry at one hit.
struct Tracer::TextureShading {
  const Ray& ray;
  const Hit& hit;
  const InteriorStack& media;
  int level;
  double weight;
  int nesting;
  Vec3 raw;  // the surface's normal, facing the ray
  // The texture patterns the point has gone through, the outermost first.
  std::vector<const ir::Texture*> parents;
  // Per light: 1 once its colour at the point (shadows included) is known, as POV-Ray caches it
  // for the layers and entries of one hit.
  std::vector<uint8_t> light_known;
  std::vector<Vec3> light_colour;
};

Vec3 Tracer::shade_texture(const Ray& ray, const Hit& hit, const InteriorStack& media, int level, double weight,
                           int nesting) {
  TextureShading ts{ray, hit, media, level, weight, nesting, Vec3(0.0), {}, {}, {}};
  ts.raw = glm::dot(hit.normal, ray.direction) > 0 ? -hit.normal : hit.normal;
  ts.light_known.assign(scene_.lights.size(), 0);
  ts.light_colour.resize(scene_.lights.size());
  return texture_colour(ts, scene_.objects[hit.object].texture, hit.point);
}

Vec3 Tracer::texture_colour(TextureShading& ts, uint32_t index, const Vec3& q) {
  if (index >= scene_.textures.size()) return Vec3(0.0);
  const ir::Texture& tex = scene_.textures[index];
  if (tex.pattern.empty()) return layers_colour(ts, tex, q);
  const ir::Pattern& p = tex.pattern.front();
  const Vec3 pq = pattern_point(p, q);
  ts.parents.push_back(&tex);
  Vec3 out(0.0);
  if (p.kind == ir::PatternKind::Average) {
    double total = 0;
    for (size_t i = 0; i < tex.entries.size(); ++i) {
      out += texture_colour(ts, tex.entries[i], pq) * p.map[i].value;
      total += p.map[i].value;
    }
    out /= total;
  } else {
    const TextureBlend b = texture_blend(p, pattern_value(p, pq));
    out = texture_colour(ts, tex.entries[b.b], pq);
    if (b.a != b.b) out = b.wb * out + (1.0 - b.wb) * texture_colour(ts, tex.entries[b.a], pq);
  }
  ts.parents.pop_back();
  return out;
}

Vec3 Tracer::layer_normal(const TextureShading& ts, uint32_t index, const Vec3& q) const {
  const int waves = scene_.settings.number_of_waves;
  if (ts.parents.empty()) return perturb_normal(scene_.normals, index, q, ts.raw, waves);
  // Into the space of the innermost pattern, tilted there, and back out (POV-Ray's Warp_Normal
  // and UnWarp_Normal over the texture patterns passed through).
  Vec3 n = ts.raw;
  for (const ir::Texture* t : ts.parents) n = glm::normalize(t->normal_to_pattern * n);
  n = perturb_normal(scene_.normals, index, q, n, waves);
  for (auto it = ts.parents.rbegin(); it != ts.parents.rend(); ++it)
    n = glm::normalize((*it)->normal_to_world * n);
  return n;
}

Vec3 Tracer::light_at(TextureShading& ts, size_t k, const LightRay& r, const Vec3& colour) {
  if (!ts.light_known[k]) {
    const ir::Light& light = scene_.lights[k];
    const Vec3& p = ts.hit.point;
    ts.light_colour[k] = light.area ? area_light_arriving(k, p, r, colour) : light_arriving(k, p, r.dir, r.depth, colour);
    ts.light_known[k] = 1;
  }
  return ts.light_colour[k];
}

Vec3 Tracer::layers_colour(TextureShading& ts, const ir::Texture& tex, const Vec3& q) {
  const ir::Settings& s = scene_.settings;
  const Vec3& d = ts.ray.direction;
  const Vec3& p = ts.hit.point;
  const bool double_lit = scene_.objects[ts.hit.object].flags & ir::kDoubleIlluminate;
  constexpr size_t kInline = 8;
  Mirror inline_mirrors[kInline];
  std::vector<Mirror> more;
  if (tex.layers.size() > kInline) more.resize(tex.layers.size());
  Mirror* mirrors = more.empty() ? inline_mirrors : more.data();
  size_t used = 0;

  Vec3 colour(0.0);
  Vec3 fil(1.0);  // what the layers so far let through
  double trans = 1.0;
  Vec3 top = ts.raw;
  bool top_tilted = false;
  for (size_t i = 0; i < tex.layers.size() && trans > s.min_weight; ++i) {
    const ir::TextureLayer& layer = tex.layers[i];
    const bool tilted = layer.normal < scene_.normals.size();
    const Vec3 n = tilted ? layer_normal(ts, layer.normal, q) : ts.raw;
    if (i == 0) {
      top = n;
      top_tilted = tilted;
    }
    ir::Pigment evaluated;
    const ir::Pigment& pigment = layer.pigment.pattern == ir::kNoPattern
                                     ? layer.pigment
                                     : (evaluated = evaluate_pigment(scene_, layer.pigment, q));
    const ir::Finish& finish = finish_at(scene_, layer.finish);
    Reflectivity refl;
    if (finish.reflection != Vec3(0.0) || finish.reflection_min != Vec3(0.0))
      refl = reflectivity(finish, -glm::dot(d, n), ts.media.relative_ior(ts.hit.medium, world_.iors()),
                          pigment.color);
    refl.weight *= ts.weight * trans;
    mirrors[used++] = {n, refl, &finish, tilted};

    Vec3 lit = ambient_term(pigment, finish, s.ambient_light);
    if (finish.diffuse != 0 || finish.phong != 0 || finish.specular != 0) {
      for (size_t k = 0; k < scene_.lights.size(); ++k) {
        const ir::Light& light = scene_.lights[k];
        if (is_black(light.color)) continue;
        const LightRay r = light_ray(light, p);
        Vec3 lc = light.color;
        if (light.kind != ir::LightKind::Point || light.fade_power > 0) {
          lc *= light_attenuation(light, p, r);
          if (is_black(lc)) continue;
        }
        const double n_dot_l = glm::dot(n, r.dir);
        if (!(n_dot_l >= kEpsilon) && !(double_lit && !std::isnan(n_dot_l))) continue;
        if (!light.shadowless) {
          lc = light_at(ts, k, r, lc);
          if (is_black(lc)) continue;
        }
        Vec3 one = diffuse_term(pigment, finish, n_dot_l, lc);
        if (!light.shadowless)
          one += phong_term(pigment, finish, s.compat, d, n, r.dir, lc) +
                 specular_term(pigment, finish, s.compat, d, n, r.dir, lc);
        if (finish.irid > 0) one *= irid_factor(finish, s.irid_wavelength, n, r.dir, d, irid_noise(finish, p));
        lit += one;
      }
    }
    colour += lit * fil;
    fil *= filter_colour(pigment);
    if (finish.conserve_energy) fil *= energy_left(refl);
    trans = std::min(1.0, std::abs(grey(fil)));
  }

  auto mirror_ray = [&](const Vec3& normal, bool tilted) {
    return tilted ? reflect_tilted(d, normal, ts.raw) : glm::normalize(mirror(d, normal));
  };
  // Transmission through every layer: straight on, refracted by the top layer's normal, or
  // totally reflected.
  bool total_internal_reflection = false;
  if (trans > s.min_weight) {
    const double w = ts.weight * max3(glm::abs(fil));
    InteriorStack inner = ts.media;
    const double eta = inner.cross(ts.hit.medium, world_.iors());
    if (std::abs(eta - 1.0) < kEpsilon) {
      colour += fil * trace({p, d}, inner, ts.level, true, w, RayKind::Refracted, ts.nesting + 1);
    } else {
      Vec3 bent;
      const Vec3 facing = top_tilted && glm::dot(d, top) > 0 ? -top : top;
      if (refract(d, facing, eta, bent)) {
        colour += fil * trace({p, bent}, inner, ts.level, false, w, RayKind::Refracted, ts.nesting + 1);
      } else {
        total_internal_reflection = true;
        colour += trace({p, mirror_ray(top, top_tilted)}, ts.media, ts.level, false, w, RayKind::Reflected,
                        ts.nesting + 1);
      }
    }
  }

  // Each layer's reflection; after total internal reflection, not the layers whose normal is
  // the top one's (that mirror ray is already traced).
  for (size_t i = 0; i < used; ++i) {
    const Mirror& m = mirrors[i];
    if (m.reflection.colour == Vec3(0.0)) continue;
    if (total_internal_reflection && glm::all(glm::lessThanEqual(glm::abs(m.normal - top), Vec3(kEpsilon))))
      continue;
    const Vec3 dir = mirror_ray(m.normal, m.tilted);
    Vec3 c = trace({p, dir}, ts.media, ts.level, false, m.reflection.weight, RayKind::Reflected, ts.nesting + 1);
    if (m.finish->irid > 0)
      c *= irid_factor(*m.finish, s.irid_wavelength, m.normal, dir, d, irid_noise(*m.finish, p));
    colour += reflected(m.reflection, *m.finish, c);
  }
  return colour;
}

}  // namespace povc::trace
