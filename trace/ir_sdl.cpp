// `povc --dump-expanded`: the scene as the interpreter left it, written back as plain SDL that
// POV-Ray and povc both read: every include read, every macro, loop and condition run, every
// name replaced by its value. Each number is written with the digits that read back to the same
// double, so that the file renders to the same picture.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "trace/function.h"
#include "trace/ir.h"

namespace povc::ir {
namespace {

constexpr double kPi = 3.1415926535897932384626;

double tidy(double v) { return v == 0 ? 0.0 : v; }
// The shortest form that reads back to the same double.
std::string num(double v) { return fmt::format("{}", tidy(v)); }
std::string vec(const Vec3& v) { return fmt::format("<{}, {}, {}>", num(v.x), num(v.y), num(v.z)); }

struct ShapeSdl {
  std::string operator()(const Sphere& s) const {
    return fmt::format("sphere {{ {}, {}", vec(s.center), num(s.radius));
  }
  std::string operator()(const Box& b) const { return fmt::format("box {{ {}, {}", vec(b.lo), vec(b.hi)); }
  std::string operator()(const Cylinder& c) const {
    return fmt::format("cylinder {{ {}, {}, {}{}", vec(c.base), vec(c.cap), num(c.radius),
                       c.open ? " open" : "");
  }
  std::string operator()(const Cone& c) const {
    return fmt::format("cone {{ {}, {}, {}, {}{}", vec(c.base), num(c.base_radius), vec(c.cap),
                       num(c.cap_radius), c.open ? " open" : "");
  }
  std::string operator()(const Plane& p) const {
    return fmt::format("plane {{ {}, {}", vec(p.normal), num(p.distance));
  }
  std::string operator()(const Quadric& q) const {
    return fmt::format("quadric {{ <{}, {}, {}>, <{}, {}, {}>, <{}, {}, {}>, {}", num(q.a), num(q.b),
                       num(q.c), num(q.d), num(q.e), num(q.f), num(q.g), num(q.h), num(q.i), num(q.j));
  }
  std::string operator()(const Triangle& t) const {
    return fmt::format("triangle {{ {}, {}, {}", vec(t.p[0]), vec(t.p[1]), vec(t.p[2]));
  }
  std::string operator()(const SmoothTriangle& t) const {
    return fmt::format("smooth_triangle {{ {}, {}, {}, {}, {}, {}", vec(t.p[0]), vec(t.n[0]), vec(t.p[1]),
                       vec(t.n[1]), vec(t.p[2]), vec(t.n[2]));
  }
  std::string operator()(const ModelRef& m) const { return m->sdl(); }
  std::string operator()(const Csg& c) const {
    static constexpr const char* kOp[] = {"union", "intersection", "merge"};
    return fmt::format("{} {{", kOp[static_cast<int>(c.op)]);
  }
};

// POV-Ray's `matrix <m00, m01, m02, m10, ..., m32>`: x' = x m00 + y m10 + z m20 + m30.
std::string matrix(const Mat4& m) {
  std::string out = "matrix <";
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 3; ++col) out += fmt::format("{}{}", row || col ? ", " : "", num(m[row][col]));
  }
  return out + ">";
}

const char* pattern_word(PatternKind k) {
  switch (k) {
    case PatternKind::Checker: return "checker";
    case PatternKind::Hexagon: return "hexagon";
    case PatternKind::Brick: return "brick";
    case PatternKind::Gradient: return "gradient";
    case PatternKind::Marble: return "marble";
    case PatternKind::Wood: return "wood";
    case PatternKind::Onion: return "onion";
    case PatternKind::Spherical: return "spherical";
    case PatternKind::Cylindrical: return "cylindrical";
    case PatternKind::Planar: return "planar";
    case PatternKind::Radial: return "radial";
    case PatternKind::Boxed: return "boxed";
    case PatternKind::Agate: return "agate";
    case PatternKind::Bozo: return "bozo";
    case PatternKind::Granite: return "granite";
    case PatternKind::Leopard: return "leopard";
    case PatternKind::Dents: return "dents";
    case PatternKind::Wrinkles: return "wrinkles";
    case PatternKind::Average: return "average";
    case PatternKind::Function: return "function";
    case PatternKind::ImageMap: return "image_map";
    case PatternKind::ImagePattern: return "image_pattern";
    case PatternKind::Crackle: return "crackle";
    case PatternKind::Cells: return "cells";
    case PatternKind::Spiral1: return "spiral1";
    case PatternKind::Spiral2: return "spiral2";
    case PatternKind::Fractal: return "mandel";
    case PatternKind::Tiling: return "tiling";
  }
  return "bozo";
}

// The pattern keyword with what it takes right after it (spiral's arms, a fractal's kind,
// julia's constant and the iterations).
std::string pattern_keyword(const Pattern& t) {
  if (t.kind == PatternKind::Spiral1 || t.kind == PatternKind::Spiral2)
    return fmt::format("{} {}", pattern_word(t.kind), t.arms);
  if (t.kind == PatternKind::Tiling) return fmt::format("tiling {}", t.tiling);
  if (t.kind != PatternKind::Fractal) return pattern_word(t.kind);
  const Fractal& f = t.fractal;
  const std::string c = fmt::format("<{}, {}>, ", num(f.julia_re), num(f.julia_im));
  switch (f.kind) {
    case FractalKind::Mandel: return fmt::format("mandel {}", f.iterations);
    case FractalKind::Julia: return fmt::format("julia {}{}", c, f.iterations);
    case FractalKind::Magnet1Mandel: return fmt::format("magnet 1 mandel {}", f.iterations);
    case FractalKind::Magnet1Julia: return fmt::format("magnet 1 julia {}{}", c, f.iterations);
    case FractalKind::Magnet2Mandel: return fmt::format("magnet 2 mandel {}", f.iterations);
    case FractalKind::Magnet2Julia: return fmt::format("magnet 2 julia {}{}", c, f.iterations);
  }
  return "mandel 1";
}

// The modifiers only some patterns take: crackle's and the fractals'.
std::string pattern_options(const Pattern& t) {
  if (t.kind == PatternKind::Crackle)
    return fmt::format(" form {} metric {} offset {}{}", vec(t.crackle.form), num(t.crackle.metric),
                       num(t.crackle.offset), t.crackle.solid ? " solid" : "");
  if (t.kind != PatternKind::Fractal) return "";
  const Fractal& f = t.fractal;
  std::string out = fmt::format(" interior {}, {} exterior {}, {}", f.interior_type, num(f.interior_factor),
                                f.exterior_type, num(f.exterior_factor));
  if (f.kind == FractalKind::Mandel || f.kind == FractalKind::Julia) out += fmt::format(" exponent {}", f.exponent);
  return out;
}

const char* wave_word(Wave w) {
  switch (w) {
    case Wave::Ramp: return "ramp_wave";
    case Wave::Triangle: return "triangle_wave";
    case Wave::Sine: return "sine_wave";
    case Wave::Scallop: return "scallop_wave";
    case Wave::Cubic: return "cubic_wave";
    case Wave::Poly: return "poly_wave";
  }
  return "ramp_wave";
}

// A warp of a pattern's chain as written: a transform as its matrix.
std::string warp_sdl(const Warp& w) {
  switch (w.kind) {
    case WarpKind::Transform: return matrix(glm::inverse(w.to_local));
    case WarpKind::Turbulence:
      return fmt::format("warp {{ turbulence {} octaves {} omega {} lambda {} }}", vec(w.turbulence),
                         w.octaves, num(w.omega), num(w.lambda));
    case WarpKind::Repeat: {
      Vec3 r(0.0);
      r[w.axis] = w.width;
      const Vec3 flip(w.flip.x < 0 ? 1 : 0, w.flip.y < 0 ? 1 : 0, w.flip.z < 0 ? 1 : 0);
      return fmt::format("warp {{ repeat {} offset {} flip {} }}", vec(r), vec(w.offset), vec(flip));
    }
    case WarpKind::BlackHole:
      return fmt::format("warp {{ black_hole {}, {} strength {} falloff {}{} type {}{} }}", vec(w.center),
                         num(w.radius), num(w.strength), num(w.power), w.inverted ? " inverse" : "", w.type,
                         w.repeat ? " repeat " + vec(w.repeat_vector) : "");
  }
  return "";
}

// The names print_sdl declares its pattern and pigment functions by (a function's expression
// calls them by name, as SDL has no other way to write them), for the one call that fills it.
thread_local const std::unordered_map<const Function*, std::string>* g_function_names = nullptr;

}  // namespace

std::string sdl_function_name(const Function& f) {
  if (g_function_names)
    if (auto it = g_function_names->find(&f); it != g_function_names->end()) return it->second;
  return "povc_function";
}

namespace {

// An image's block after its keyword: `{ png "file" map_type 1 ... }`.
std::string image_block(const ImageMap& m, const char* extra) {
  std::string out = "{ " + (m.data ? m.data->source : std::string("png \"\""));
  out += fmt::format(" map_type {}", static_cast<int>(m.map_type));
  if (m.once) out += " once";
  if (m.interpolate) out += fmt::format(" interpolate {}", m.interpolate);
  if (m.filter_all != 0) out += fmt::format(" filter all {}", num(m.filter_all));
  if (m.transmit_all != 0) out += fmt::format(" transmit all {}", num(m.transmit_all));
  if (m.data && (m.width != m.data->width || m.height != m.data->height))
    out += fmt::format(" repeat <{}, {}>", num(m.width / m.data->width), num(m.height / m.data->height));
  if (m.data && (m.offset_x != 0 || m.offset_y != 0))
    out += fmt::format(" offset <{}, {}>", num(-m.offset_x / m.data->width), num(-m.offset_y / m.data->height));
  if (m.use == ImageUse::Index) out += " use_index";
  if (m.use == ImageUse::Alpha) out += " use_alpha";
  return out + extra + " }";
}

// A pattern's keyword and what follows it: `function { EXPRESSION }` for a function.
std::string pattern_head(const Pattern& t) {
  if (t.kind == PatternKind::Function && t.function) {
    // A pattern gives the function x, y and z, whatever it names its parameters.
    const std::vector<std::string> xyz{"x", "y", "z"};
    const std::vector<std::string> args(xyz.begin(), xyz.begin() + std::min<std::ptrdiff_t>(3, std::ssize(t.function->params)));
    return "function { " + function_expression(*t.function, args, sdl_function_name) + " }";
  }
  std::string out = pattern_keyword(t);
  if (t.kind == PatternKind::Gradient) out += " " + vec(t.gradient);
  if (t.kind == PatternKind::ImagePattern && t.image) out += " " + image_block(*t.image, "");
  return out;
}
std::string pattern_modifiers(const Pattern& t);

// A pigment's body (what goes between its braces). A pattern's transform is from world space,
// so the pigment is written after the object's own transform.
std::string pigment_body(const Scene& scene, const Pigment& p) {
  if (p.pattern == kNoPattern || p.pattern >= scene.patterns.size())
    return fmt::format("rgbft <{}, {}, {}, {}, {}>", num(p.color.x), num(p.color.y), num(p.color.z),
                       num(p.filter), num(p.transmit));
  const Pattern& t = scene.patterns[p.pattern];
  if (t.kind == PatternKind::ImageMap) {
    std::string out = std::string(pattern_word(t.kind)) + " " + (t.image ? image_block(*t.image, "") : std::string("{ }"));
    for (auto w = t.warps.rbegin(); w != t.warps.rend(); ++w) out += " " + warp_sdl(*w);
    if (!t.identity) out += " " + matrix(glm::inverse(t.to_pattern));
    return out;
  }
  std::string out = pattern_head(t);
  const bool list =
      t.kind == PatternKind::Checker || t.kind == PatternKind::Hexagon || t.kind == PatternKind::Brick;
  if (list) {
    for (const PatternMapEntry& e : t.map) out += " pigment { " + pigment_body(scene, e.pigment) + " }";
  } else {
    out += " pigment_map {";
    for (const PatternMapEntry& e : t.map)
      out += fmt::format(" [{} {}]", num(e.value), pigment_body(scene, e.pigment));
    out += " }";
  }
  return out + pattern_modifiers(t);
}

// What follows a pattern's map or list: its own items, waves, turbulence, warps and transform.
std::string pattern_modifiers(const Pattern& t) {
  const bool list =
      t.kind == PatternKind::Checker || t.kind == PatternKind::Hexagon || t.kind == PatternKind::Brick;
  std::string out;
  if (t.kind == PatternKind::Brick)
    out += fmt::format(" brick_size {} mortar {}", vec(t.brick_size), num(t.mortar));
  if (t.kind == PatternKind::Agate) out += fmt::format(" agate_turb {}", num(t.agate_turb));
  out += pattern_options(t);
  if (!list) {
    out += fmt::format(" {} frequency {} phase {}", wave_word(t.wave), num(t.frequency), num(t.phase));
    if (t.wave == Wave::Poly) out += fmt::format(" {}", num(t.exponent));
  }
  if (t.noise_generator != 2) out += fmt::format(" noise_generator {}", t.noise_generator);
  if (t.has_turbulence)
    out += fmt::format(" turbulence {} octaves {} omega {} lambda {}", vec(t.turbulence), t.octaves,
                       num(t.omega), num(t.lambda));
  for (auto w = t.warps.rbegin(); w != t.warps.rend(); ++w) out += " " + warp_sdl(*w);
  if (!t.identity) out += " " + matrix(glm::inverse(t.to_pattern));
  return out;
}

const char* normal_word(NormalKind k) {
  switch (k) {
    case NormalKind::Bumps: return "bumps";
    case NormalKind::Dents: return "dents";
    case NormalKind::Wrinkles: return "wrinkles";
    case NormalKind::Ripples: return "ripples";
    case NormalKind::Waves: return "waves";
    case NormalKind::Quilted: return "quilted";
    case NormalKind::Slope: return "";
    case NormalKind::BumpMap: return "bump_map";
  }
  return "bumps";
}

// A normal's body (between its braces); like a pigment's, its transform is from world space, and
// a normal_map's entries are in its pattern's space.
std::string normal_body(const Scene& scene, const Normal& n) {
  const Pattern& t = n.pattern;
  std::string out = n.kind == NormalKind::Slope ? pattern_head(t) : normal_word(n.kind);
  if (n.kind == NormalKind::BumpMap) {
    out += " " + (t.image ? image_block(*t.image, fmt::format(" bump_size {}", num(n.amount)).c_str())
                          : std::string("{ }"));
    for (auto w = t.warps.rbegin(); w != t.warps.rend(); ++w) out += " " + warp_sdl(*w);
    if (!t.identity) out += " " + matrix(glm::inverse(t.to_pattern));
    return out;
  }
  const bool list =
      t.kind == PatternKind::Checker || t.kind == PatternKind::Hexagon || t.kind == PatternKind::Brick;
  auto entry = [&](const NormalMapEntry& e) {
    return e.normal < scene.normals.size() ? normal_body(scene, scene.normals[e.normal]) : std::string("bumps 0");
  };
  if (list) {
    for (const NormalMapEntry& e : n.normal_map) out += " normal { " + entry(e) + " }";
  }
  out += " " + num(n.amount);
  if (!list && !n.normal_map.empty()) {
    out += " normal_map {";
    for (const NormalMapEntry& e : n.normal_map) out += fmt::format(" [{} {}]", num(e.value), entry(e));
    out += " }";
  }
  if (t.kind == PatternKind::Brick && n.kind == NormalKind::Slope)
    out += fmt::format(" brick_size {} mortar {}", vec(t.brick_size), num(t.mortar));
  if (n.kind == NormalKind::Slope && !list) {
    out += fmt::format(" accuracy {} {} frequency {} phase {}", num(n.accuracy), wave_word(t.wave),
                       num(t.frequency), num(t.phase));
    if (t.wave == Wave::Poly) out += fmt::format(" {}", num(t.exponent));
    if (t.kind == PatternKind::Agate) out += fmt::format(" agate_turb {}", num(t.agate_turb));
    out += pattern_options(t);
    if (!n.slope_map.empty()) {
      out += " slope_map {";
      for (const SlopeMapEntry& e : n.slope_map)
        out += fmt::format(" [{} <{}, {}>]", num(e.value), num(e.height), num(e.slope));
      out += " }";
    }
  }
  if (n.kind == NormalKind::Ripples || n.kind == NormalKind::Waves)
    out += fmt::format(" frequency {} phase {}", num(t.frequency), num(t.phase));
  if (n.kind == NormalKind::Quilted) out += fmt::format(" control0 {} control1 {}", num(n.control0), num(n.control1));
  if (t.noise_generator != 2) out += fmt::format(" noise_generator {}", t.noise_generator);
  if (t.has_turbulence)
    out += fmt::format(" turbulence {} octaves {} omega {} lambda {}", vec(t.turbulence), t.octaves,
                       num(t.omega), num(t.lambda));
  if (n.no_bump_scale) out += " no_bump_scale";
  if (!t.identity) out += " " + matrix(glm::inverse(t.to_pattern));
  return out;
}

// One object, a CSG node with its children and clips inside it (their transforms are whole, so
// the node has none); a child's surface is its own, so the node's is not written.
std::string finish_sdl(const Finish& f) {
  std::string out = fmt::format(
      "finish {{ ambient rgb {} diffuse {} brilliance {} phong {} phong_size {} specular {} roughness {}",
      vec(f.ambient), num(f.diffuse), num(f.brilliance), num(f.phong), num(f.phong_size), num(f.specular),
      num(f.roughness));
  if (f.metallic != 0) out += fmt::format(" metallic {}", num(f.metallic));
  if (f.reflection_min == f.reflection && !f.reflection_fresnel && f.reflection_falloff == 1 &&
      f.reflection_metallic == 0) {
    out += fmt::format(" reflection rgb {}", vec(f.reflection));
  } else {
    out += fmt::format(" reflection {{ rgb {}, rgb {}{} falloff {} metallic {} }}", vec(f.reflection_min),
                       vec(f.reflection), f.reflection_fresnel ? " fresnel on" : "", num(f.reflection_falloff),
                       num(f.reflection_metallic));
  }
  if (f.reflection_exponent != 1) out += fmt::format(" reflection_exponent {}", num(1.0 / f.reflection_exponent));
  if (f.conserve_energy) out += " conserve_energy";
  if (f.irid != 0)
    out += fmt::format(" irid {{ {} thickness {} turbulence {} }}", num(f.irid), num(f.irid_thickness),
                       num(f.irid_turbulence));
  return out + " }";
}

// One layer's body: its pigment, normal and finish.
std::string layer_body(const Scene& scene, const TextureLayer& layer) {
  static const Finish kDefault;
  std::string out = "pigment { " + pigment_body(scene, layer.pigment) + " }";
  if (layer.normal < scene.normals.size()) out += " normal { " + normal_body(scene, scene.normals[layer.normal]) + " }";
  return out + " " + finish_sdl(layer.finish < scene.finishes.size() ? scene.finishes[layer.finish] : kDefault);
}

// A texture pattern's body. An entry of several layers cannot be written in a texture_map
// without a declared name: its top layer stands for it (a comment says so).
std::string texture_pattern_body(const Scene& scene, const Texture& t) {
  const Pattern& p = t.pattern.front();
  auto entry = [&](uint32_t k) -> std::string {
    if (k >= scene.textures.size()) return "pigment { rgb 0 }";
    const Texture& e = scene.textures[k];
    if (!e.pattern.empty()) return texture_pattern_body(scene, e);
    if (e.layers.empty()) return "pigment { rgb 0 }";
    std::string body = layer_body(scene, e.layers.front());
    if (e.layers.size() > 1) body += " /* povc: only its top layer is written */";
    return body;
  };
  std::string out = pattern_head(p);
  const bool list =
      p.kind == PatternKind::Checker || p.kind == PatternKind::Hexagon || p.kind == PatternKind::Brick;
  if (list) {
    for (uint32_t k : t.entries) out += " texture { " + entry(k) + " }";
  } else {
    out += " texture_map {";
    for (size_t i = 0; i < t.entries.size(); ++i)
      out += fmt::format(" [{} {}]", num(p.map[i].value), entry(t.entries[i]));
    out += " }";
  }
  return out + pattern_modifiers(p);
}

// A layered or patterned texture: its layers from the bottom up, as they are written.
std::string texture_sdl(const Scene& scene, uint32_t index, const std::string& indent) {
  const Texture& t = scene.textures[index];
  if (!t.pattern.empty()) return indent + "texture { " + texture_pattern_body(scene, t) + " }\n";
  std::string out;
  for (auto it = t.layers.rbegin(); it != t.layers.rend(); ++it)
    out += indent + "texture { " + layer_body(scene, *it) + " }\n";
  return out;
}

void object_sdl(const Scene& scene, const Object& o, std::string& out) {
  out += std::visit(ShapeSdl{}, o.shape);
  if (const auto* csg = std::get_if<Csg>(&o.shape)) {
    out += "\n";
    for (uint32_t k : csg->children) object_sdl(scene, scene.objects[k], out);
    if (!csg->clips.empty()) {
      out += "clipped_by {\n";
      for (uint32_t k : csg->clips) object_sdl(scene, scene.objects[k], out);
      out += "}\n";
    }
    if (!csg->bounds.empty()) {
      out += "bounded_by {\n";
      for (uint32_t k : csg->bounds) object_sdl(scene, scene.objects[k], out);
      out += "}\n";
    }
  } else {
    const Finish& f = finish_of(scene, o);
    out += "\n";
    if (!o.transform->identity) out += "  " + matrix(o.transform->to_world) + "\n";
    if (o.texture < scene.textures.size()) {
      out += texture_sdl(scene, o.texture, "  ");
    } else {
      out += "  pigment { " + pigment_body(scene, o.pigment) + " }\n";
      if (o.normal < scene.normals.size()) out += "  normal { " + normal_body(scene, scene.normals[o.normal]) + " }\n";
      out += "  " + finish_sdl(f) + "\n";
    }
    if (f.ior != 1) out += fmt::format("  interior {{ ior {} }}\n", num(f.ior));
  }
  if (o.inverse) out += "  inverse\n";
  if (o.no_shadow) out += "  no_shadow\n";
  out += "}\n";
}

// The pattern and pigment functions the scene's function patterns call, each before its callers.
void collect_functions(const Function& f, std::vector<const Function*>& out) {
  for (const auto& g : f.callees) collect_functions(*g, out);
  const bool named = f.kind != FunctionKind::Expression || internal_id(f) >= 0;
  if (named && std::find(out.begin(), out.end(), &f) == out.end()) out.push_back(&f);
}

// `#declare NAME = function { pigment { ... } }` for each (a pattern function as a pigment of its
// value in grey, which its calls take `.gray` of).
std::string function_declarations(const Scene& scene, std::unordered_map<const Function*, std::string>& names) {
  std::vector<const Function*> used;
  for (const Pattern& p : scene.patterns)
    if (p.function) collect_functions(*p.function, used);
  for (const Normal& n : scene.normals)
    if (n.pattern.function) collect_functions(*n.pattern.function, used);
  for (const Texture& t : scene.textures)
    for (const Pattern& p : t.pattern)
      if (p.function) collect_functions(*p.function, used);
  for (const Object& o : scene.objects)
    if (const auto* m = std::get_if<ModelRef>(&o.shape))
      for (const auto& f : (*m)->functions()) collect_functions(*f, used);
  std::string out;
  for (const Function* f : used) {
    const std::string name = fmt::format("povc_function_{}", names.size() + 1);
    names.emplace(f, name);
    if (const int id = internal_id(*f); id >= 0) {
      out += fmt::format("#declare {} = function {{ internal({}) }}\n", name, id);
      continue;
    }
    Scene own = *f->own;
    Pigment root = f->pigment;
    if (f->kind == FunctionKind::Pattern) {
      own.patterns[0].map = {{0, Pigment{}}, {1, Pigment{Vec3(1.0)}}};
      root.pattern = 0;
    }
    out += fmt::format("#declare {} = function {{ pigment {{ {} }} }}\n", name, pigment_body(own, root));
  }
  return out;
}

}  // namespace

std::string print_sdl(const Scene& scene, const std::string& source) {
  std::string out = fmt::format(
      "// {}, as povc read it: includes, macros, loops and conditions done, names replaced by values.\n"
      "#version 3.7;\n",
      source);
  std::unordered_map<const Function*, std::string> names;
  out += function_declarations(scene, names);
  g_function_names = &names;
  struct Reset {
    ~Reset() { g_function_names = nullptr; }
  } reset;
  const Settings& s = scene.settings;
  out += fmt::format(
      "global_settings {{ assumed_gamma {} ambient_light rgb {} max_trace_level {} adc_bailout {} }}\n",
      s.output_gamma == 1 ? "1.0" : num(s.output_gamma), vec(s.ambient_light), s.max_depth,
      num(s.min_weight));
  if (s.number_of_waves != 10) out += fmt::format("global_settings {{ number_of_waves {} }}\n", s.number_of_waves);
  out += fmt::format("background {{ rgb {} }}\n", vec(s.background));
  const Camera& c = scene.camera;
  out += "camera { ";
  if (c.projection != Projection::Perspective) out += fmt::format("{} ", projection_name(c.projection));
  if (c.projection == Projection::Spherical)
    out += fmt::format("angle {}, {} ", num(c.h_angle), num(c.v_angle));
  else if (c.projection != Projection::Perspective && c.projection != Projection::Orthographic)
    out += fmt::format("angle {} ", num(c.angle));
  out += "location";
  out += fmt::format(" {} direction {} up {} right {} }}\n", vec(c.location), vec(c.direction), vec(c.up),
                     vec(c.right));
  for (const Light& l : scene.lights) {
    out += fmt::format("light_source {{ {} color rgb {}", vec(l.position), vec(l.color));
    if (l.kind == LightKind::Spot)
      out += fmt::format(" spotlight radius {} falloff {}",
                         num(std::acos(std::clamp(l.radius, -1.0, 1.0)) * 180 / kPi),
                         num(std::acos(std::clamp(l.falloff, -1.0, 1.0)) * 180 / kPi));
    if (l.kind == LightKind::Cylinder)
      out += fmt::format(" cylinder radius {} falloff {}", num(l.radius), num(l.falloff));
    if (l.kind != LightKind::Point) out += fmt::format(" tightness {}", num(l.tightness));
    if (l.parallel) out += " parallel";
    if (l.kind != LightKind::Point || l.parallel) out += fmt::format(" point_at {}", vec(l.point_at));
    if (l.shadowless) out += " shadowless";
    if (l.fade_power > 0 || l.fade_distance != 0)
      out += fmt::format(" fade_distance {} fade_power {}", num(l.fade_distance), num(l.fade_power));
    if (l.area) {
      out += fmt::format(" area_light {}, {}, {}, {} adaptive {}", vec(l.axis1), vec(l.axis2), l.size1,
                         l.size2, l.adaptive);
      if (l.circular) out += " circular";
      if (l.orient) out += " orient";
    }
    out += " }\n";
  }
  if (!scene.sky.pigments.empty()) {
    out += "sky_sphere {";
    for (const Pigment& p : scene.sky.pigments) out += " pigment { " + pigment_body(scene, p) + " }";
    out += " " + matrix(glm::inverse(scene.sky.to_local)) + " }\n";
  }
  for (const Object& o : scene.objects)
    if (!o.part) object_sdl(scene, o, out);
  return out;
}

}  // namespace povc::ir
