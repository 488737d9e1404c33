// `povc --dump-ir`: the IR as stable, line-oriented text. Numbers use {:g} (six significant
// digits), with -0 written as 0 so that equal scenes print equally.
#include <fmt/format.h>

#include <string>

#include "trace/ir.h"

namespace povc::ir {
namespace {

double tidy(double v) { return v == 0 ? 0.0 : v; }
std::string num(double v) { return fmt::format("{:g}", tidy(v)); }
std::string vec(const Vec3& v) { return fmt::format("<{:g}, {:g}, {:g}>", tidy(v.x), tidy(v.y), tidy(v.z)); }
const char* yes_no(bool b) { return b ? "yes" : "no"; }

struct ShapeText {
  std::string operator()(const Sphere& s) const {
    return fmt::format("sphere center {} radius {}", vec(s.center), num(s.radius));
  }
  std::string operator()(const Box& b) const { return fmt::format("box lo {} hi {}", vec(b.lo), vec(b.hi)); }
  std::string operator()(const Cylinder& c) const {
    return fmt::format("cylinder base {} cap {} radius {} open {}", vec(c.base), vec(c.cap), num(c.radius),
                       yes_no(c.open));
  }
  std::string operator()(const Cone& c) const {
    return fmt::format("cone base {} base_radius {} cap {} cap_radius {} open {}", vec(c.base),
                       num(c.base_radius), vec(c.cap), num(c.cap_radius), yes_no(c.open));
  }
  std::string operator()(const Plane& p) const {
    return fmt::format("plane normal {} distance {}", vec(p.normal), num(p.distance));
  }
  std::string operator()(const Quadric& q) const {
    return fmt::format("quadric a {} b {} c {} d {} e {} f {} g {} h {} i {} j {}", num(q.a), num(q.b),
                       num(q.c), num(q.d), num(q.e), num(q.f), num(q.g), num(q.h), num(q.i), num(q.j));
  }
  std::string operator()(const Triangle& t) const {
    return fmt::format("triangle {} {} {}", vec(t.p[0]), vec(t.p[1]), vec(t.p[2]));
  }
  std::string operator()(const SmoothTriangle& t) const {
    return fmt::format("smooth_triangle {} {} {} normals {} {} {}", vec(t.p[0]), vec(t.p[1]), vec(t.p[2]),
                       vec(t.n[0]), vec(t.n[1]), vec(t.n[2]));
  }
  std::string operator()(const ModelRef& m) const { return m->describe(); }
  std::string operator()(const Csg& c) const {
    static constexpr const char* kOp[] = {"union", "intersection", "merge"};
    std::string out = fmt::format("{} of", kOp[static_cast<int>(c.op)]);
    for (uint32_t k : c.children) out += fmt::format(" {}", k);
    if (!c.clips.empty()) out += " clipped_by";
    for (uint32_t k : c.clips) out += fmt::format(" {}", k);
    if (!c.bounds.empty()) out += " bounded_by";
    for (uint32_t k : c.bounds) out += fmt::format(" {}", k);
    return out;
  }
};

// The affine part as three rows: x' = m00 x + m01 y + m02 z + m03, and so on.
std::string matrix(const Mat4& m) {
  std::string out = "[";
  for (int row = 0; row < 3; ++row) {
    out += fmt::format("{}[{}, {}, {}, {}]", row ? ", " : "", num(m[0][row]), num(m[1][row]), num(m[2][row]),
                       num(m[3][row]));
  }
  return out + "]";
}

const char* compat_name(Compat c) { return c == Compat::Povray37 ? "povray37" : "assignment"; }

}  // namespace

std::string dump(const Scene& scene) {
  std::string out;
  auto line = [&out](const std::string& s) {
    out += s;
    out += '\n';
  };
  const Settings& s = scene.settings;
  line("settings");
  line(fmt::format("  compat {}", compat_name(s.compat)));
  line(fmt::format("  ambient_light {}", vec(s.ambient_light)));
  line(fmt::format("  background {}", vec(s.background)));
  line(fmt::format("  max_depth {}", s.max_depth));
  line(fmt::format("  min_weight {}", num(s.min_weight)));
  if (s.output_gamma != 1) line(fmt::format("  output_gamma {}", num(s.output_gamma)));

  const Camera& c = scene.camera;
  line("camera");
  if (c.projection != Projection::Perspective)
    line(fmt::format("  {} angle {} {} {}", projection_name(c.projection), num(c.angle), num(c.h_angle),
                     num(c.v_angle)));
  line(fmt::format("  location {}", vec(c.location)));
  line(fmt::format("  direction {}", vec(c.direction)));
  line(fmt::format("  up {}", vec(c.up)));
  line(fmt::format("  right {}", vec(c.right)));

  line(fmt::format("lights {}", scene.lights.size()));
  for (size_t k = 0; k < scene.lights.size(); ++k) {
    const Light& l = scene.lights[k];
    line(fmt::format("  light {} position {} color {}", k, vec(l.position), vec(l.color)));
    if (l.kind != LightKind::Point)
      line(fmt::format("    {} point_at {} radius {} falloff {} tightness {}",
                       l.kind == LightKind::Spot ? "spotlight" : "cylinder", vec(l.point_at), num(l.radius),
                       num(l.falloff), num(l.tightness)));
    else if (l.parallel)
      line(fmt::format("    point_at {}", vec(l.point_at)));
    if (l.parallel) line("    parallel");
    if (l.shadowless) line("    shadowless");
    if (l.fade_power > 0 || l.fade_distance != 0)
      line(fmt::format("    fade_distance {} fade_power {}", num(l.fade_distance), num(l.fade_power)));
    if (l.area)
      line(fmt::format("    area_light {} {} {} {} adaptive {}{}{}", vec(l.axis1), vec(l.axis2), l.size1,
                       l.size2, l.adaptive, l.circular ? " circular" : "", l.orient ? " orient" : ""));
  }

  line(fmt::format("finishes {}", scene.finishes.size()));
  for (size_t k = 0; k < scene.finishes.size(); ++k) {
    const Finish& f = scene.finishes[k];
    line(fmt::format("  finish {}", k));
    line(fmt::format("    ambient {} diffuse {} brilliance {}", vec(f.ambient), num(f.diffuse),
                     num(f.brilliance)));
    line(fmt::format("    phong {} phong_size {} specular {} roughness {} metallic {}", num(f.phong),
                     num(f.phong_size), num(f.specular), num(f.roughness), num(f.metallic)));
    line(fmt::format("    reflection {} ior {}", vec(f.reflection), num(f.ior)));
  }

  if (!scene.patterns.empty()) {
    line(fmt::format("patterns {}", scene.patterns.size()));
    for (size_t k = 0; k < scene.patterns.size(); ++k) {
      const Pattern& t = scene.patterns[k];
      line(fmt::format("  pattern {} kind {} wave {} frequency {} phase {} turbulence {}", k,
                       static_cast<int>(t.kind), static_cast<int>(t.wave), num(t.frequency), num(t.phase),
                       t.has_turbulence ? vec(t.turbulence) : std::string("none")));
      if (!t.identity) line(fmt::format("    to_pattern {}", matrix(t.to_pattern)));
      for (const PatternMapEntry& e : t.map) {
        const Pigment& c = e.pigment;
        if (c.pattern != kNoPattern)
          line(fmt::format("    [{} pattern {}]", num(e.value), c.pattern));
        else
          line(fmt::format("    [{} color {} filter {} transmit {}]", num(e.value), vec(c.color),
                           num(c.filter), num(c.transmit)));
      }
    }
  }
  if (!scene.normals.empty()) {
    line(fmt::format("normals {}", scene.normals.size()));
    for (size_t k = 0; k < scene.normals.size(); ++k) {
      const Normal& n = scene.normals[k];
      line(fmt::format("  normal {} kind {} pattern {} amount {} accuracy {} slope_map {}", k,
                       static_cast<int>(n.kind), static_cast<int>(n.pattern.kind), num(n.amount),
                       num(n.accuracy), n.slope_map.size()));
      for (const NormalMapEntry& e : n.normal_map) line(fmt::format("    [{} normal {}]", num(e.value), e.normal));
      if (!n.pattern.identity) line(fmt::format("    to_pattern {}", matrix(n.pattern.to_pattern)));
    }
  }
  if (!scene.sky.pigments.empty()) {
    std::string sky = "sky_sphere";
    for (const Pigment& c : scene.sky.pigments)
      sky += c.pattern != kNoPattern ? fmt::format(" pattern {}", c.pattern) : " color " + vec(c.color);
    line(sky);
  }
  line(fmt::format("objects {}", scene.objects.size()));
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const Object& o = scene.objects[k];
    line(fmt::format("  object {} {}", k, std::visit(ShapeText{}, o.shape)));
    const Pigment& p = o.pigment;
    line(fmt::format("    color {} filter {} transmit {} finish {}{}{}{}{}", vec(p.color), num(p.filter),
                     num(p.transmit), o.finish, o.no_shadow ? " no_shadow" : "",
                     o.finite ? "" : " infinite", o.inverse ? " inverse" : "", o.part ? " part" : ""));
    if (p.pattern != kNoPattern) line(fmt::format("    pattern {}", p.pattern));
    if (o.normal != kNoNormal) line(fmt::format("    normal {}", o.normal));
    if (!o.transform->identity) line(fmt::format("    to_world {}", matrix(o.transform->to_world)));
    if (o.finite) {
      const Aabb box = world_bounds(scene, static_cast<uint32_t>(k));
      line(fmt::format("    world_box {} {}", vec(box.lo), vec(box.hi)));
    }
  }
  return out;
}

}  // namespace povc::ir
