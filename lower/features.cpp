#include "lower/features.h"

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "grammar/keywords.h"

namespace povc::lower {

namespace {

struct Entry {
  Context context;
  std::string_view keyword;
  std::string_view what;
  bool passed_over = false;
  ItemArg arg = ItemArg::None;
};

// Words povc's later issues read: shapes and CSG, patterns and maps, lights, cameras, media.
constexpr std::string_view kShapes[] = {
    "light_group", "ovus", "parametric",
    "sphere_sweep"};
constexpr std::string_view kPatterns[] = {
    "agate",        "aoi",       "average",       "boxed",    "bozo",     "brick",
    "bumps",        "cells",     "checker",       "crackle",  "cubic",    "cylindrical",
    "density_file", "dents",     "facets",        "function", "gradient", "granite",
    "hexagon",      "image_map", "image_pattern", "julia",    "leopard",  "magnet",
    "mandel",       "marble",    "object",        "onion",    "pavement", "pigment_pattern",
    "planar",       "quilted",   "radial",        "ripples",  "slope",    "spherical",
    "spiral1",      "spiral2",   "spotted",       "square",   "tiling",   "triangular",
    "waves",        "wood",      "wrinkles"};
constexpr std::string_view kPatternModifiers[] = {"color_map",
                                                  "colour_map",
                                                  "pigment_map",
                                                  "turbulence",
                                                  "octaves",
                                                  "omega",
                                                  "lambda",
                                                  "frequency",
                                                  "phase",
                                                  "ramp_wave",
                                                  "triangle_wave",
                                                  "sine_wave",
                                                  "scallop_wave",
                                                  "cubic_wave",
                                                  "poly_wave",
                                                  "warp",
                                                  "noise_generator",
                                                  "agate_turb",
                                                  "brick_size",
                                                  "mortar",
                                                  "form",
                                                  "metric",
                                                  "offset",
                                                  "solid",
                                                  "orientation",
                                                  "dist_exp",
                                                  "major_radius",
                                                  "uv_mapping",
                                                  "exponent",
                                                  "interpolate",
                                                  "once",
                                                  "map_type",
                                                  "use_alpha",
                                                  "use_color",
                                                  "use_colour",
                                                  "use_index",
                                                  "filter",
                                                  "transmit",
                                                  "gif",
                                                  "png",
                                                  "jpeg",
                                                  "tga",
                                                  "tiff",
                                                  "ppm",
                                                  "pgm",
                                                  "sys",
                                                  "iff",
                                                  "hdr",
                                                  "exr",
                                                  "premultiplied",
                                                  "coords",
                                                  "slope_map",
                                                  "accuracy",
                                                  "num_layers",
                                                  "gamma",
                                                  "falloff",
                                                  "tolerance"};

// What povc's pigments read (lower/surface.cpp): no longer features it lacks there.
constexpr std::string_view kPigmentPatterns[] = {
    "average",   "agate",     "boxed",         "bozo",    "brick",    "bumps",     "cells",
    "checker",   "crackle",   "cylindrical",   "dents",   "function", "gradient",  "granite",
    "hexagon",   "image_map", "image_pattern", "julia",   "leopard",  "magnet",    "mandel",
    "marble",    "onion",     "pigment_pattern", "planar", "radial",  "spherical", "spiral1",
    "spiral2",   "spotted",   "tiling",        "wood",    "wrinkles"};
constexpr std::string_view kPigmentPatternModifiers[] = {
    "color_map", "colour_map",      "pigment_map", "turbulence",    "octaves",   "omega",        "lambda",
    "frequency", "phase",           "ramp_wave",   "triangle_wave", "sine_wave", "scallop_wave", "cubic_wave",
    "poly_wave", "noise_generator", "agate_turb",  "brick_size",    "mortar",    "warp",
    "form",      "metric",          "offset",      "solid",         "exponent"};

// What povc's normals read besides the pigment patterns (lower/normal.cpp).
constexpr std::string_view kNormalPatterns[] = {"bumps", "dents", "wrinkles", "ripples", "waves", "quilted"};

template <size_t N>
bool is_in(const std::string_view (&list)[N], std::string_view word) {
  for (std::string_view w : list)
    if (w == word) return true;
  return false;
}

std::vector<Entry> make_entries() {
  std::vector<Entry> e;
  auto add = [&](Context c, std::string_view kw, std::string_view what, bool passed = false,
                 ItemArg arg = ItemArg::None) {
    e.push_back({c, kw, what, passed, arg});
  };
  using A = ItemArg;
  for (std::string_view s : kShapes) {
    add(Context::Statement, s, "");
    add(Context::Value, s, "");
  }
  for (Context c : {Context::Statement, Context::Value}) {
    add(c, "rainbow", "'rainbow'");
    add(c, "media", "'media'");
  }
  for (std::string_view v : {"normal_map", "slope_map", "texture_map", "density_map", "density", "spline"}) {
    add(Context::Value, v, "");
  }
  // Object modifiers.
  add(Context::Object, "hollow", "", true, A::OptionalFloat);  // only media and fog see it
  add(Context::Object, "sturm", "", true, A::OptionalFloat);
  add(Context::Object, "hierarchy", "", true, A::OptionalFloat);
  add(Context::Object, "split_union", "", true, A::OptionalFloat);
  add(Context::Object, "no_radiosity", "", true);
  add(Context::Object, "cutaway_textures", "", true);
  add(Context::Object, "photons", "", true, A::Block);
  add(Context::Object, "radiosity", "", true, A::Block);
  for (std::string_view m : {"interior_texture",
                             "uv_mapping", "texture_list"}) {
    add(Context::Object, m, "");
  }
  // Pigments.
  for (std::string_view p : kPatterns)
    if (!is_in(kPigmentPatterns, p)) add(Context::Pigment, p, "pattern");
  for (std::string_view m : kPatternModifiers)
    if (!is_in(kPigmentPatternModifiers, m)) add(Context::Pigment, m, "");
  add(Context::Pigment, "quick_color", "", true, A::Vector);  // POV-Ray uses it only at quality < 6
  add(Context::Pigment, "quick_colour", "", true, A::Vector);
  // Normals (lower/normal.cpp): the normal-only patterns it reads, and every pigment pattern.
  for (std::string_view p : kPatterns)
    if (!is_in(kPigmentPatterns, p) && !is_in(kNormalPatterns, p)) add(Context::Normal, p, "pattern");
  for (std::string_view m : kPatternModifiers)
    if (!is_in(kPigmentPatternModifiers, m) && m != "slope_map" && m != "accuracy")
      add(Context::Normal, m, "");
  add(Context::Normal, "warp", "");
  // Finishes.
  for (std::string_view f : {"crand", "emission", "subsurface", "fresnel", "albedo"}) {
    add(Context::Finish, f, "");
  }
  add(Context::Material, "interior_texture", "");
  // Textures.
  for (std::string_view t : {"material_map", "uv_mapping"})
    add(Context::Texture, t, "");
  for (std::string_view p : kPatterns) add(Context::Texture, p, "pattern");
  add(Context::Texture, "quick_color", "", true, A::Vector);
  add(Context::Texture, "quick_colour", "", true, A::Vector);
  // Interiors.
  for (std::string_view i : {"caustics", "dispersion", "dispersion_samples", "fade_distance", "fade_power",
                             "fade_color", "fade_colour", "media"}) {
    add(Context::Interior, i, "");
  }
  // Cameras.
  for (std::string_view c : {"mesh_camera", "aperture", "blur_samples", "focal_point", "confidence",
                             "variance", "bokeh", "normal"}) {
    add(Context::Camera, c, "");
  }
  // Lights.
  for (std::string_view l : {"projected_through", "area_illumination"})
    add(Context::Light, l, "");
  add(Context::Light, "photons", "", true, A::Block);
  // Global settings.
  for (std::string_view g : {"radiosity", "photons", "subsurface"}) add(Context::Global, g, "");
  add(Context::Global, "max_intersections", "", true, A::Float);
  add(Context::Global, "hf_gray_16", "", true, A::OptionalFloat);
  add(Context::Global, "mm_per_unit", "", true, A::Float);
  return e;
}

const char* block_phrase(Context c) {
  switch (c) {
    case Context::Object: return "an object";
    case Context::Pigment: return "a pigment";
    case Context::Finish: return "a finish";
    case Context::Texture: return "a texture";
    case Context::Interior: return "an interior";
    case Context::Material: return "a material";
    case Context::Normal: return "a normal";
    case Context::Camera: return "a camera";
    case Context::Light: return "a light_source";
    case Context::Global: return "global_settings";
    default: return "";
  }
}

struct Table {
  std::deque<std::string> what;  // kept in place for the Features' views
  std::unordered_map<uint32_t, Feature> features;
};

const Table& table() {
  static const Table t = [] {
    Table out;
    const std::vector<Entry> entries = make_entries();
    for (const Entry& e : entries) {
      const auto id = grammar::find_keyword(e.keyword);
      if (!id) continue;  // a word POV-Ray 3.7.0.10 does not reserve
      std::string what;
      if (e.what == "pattern") {
        what = "pattern '" + std::string(e.keyword) + "'";
      } else if (!e.what.empty()) {
        what = std::string(e.what);
      } else if (e.context == Context::Statement || e.context == Context::Value) {
        what = "'" + std::string(e.keyword) + "'";
      } else {
        what = "'" + std::string(e.keyword) + "' in " + block_phrase(e.context);
      }
      out.what.push_back(std::move(what));
      const uint32_t key = (static_cast<uint32_t>(e.context) << 16) | *id;
      out.features.emplace(key, Feature{out.what.back(), e.passed_over, e.arg});
    }
    return out;
  }();
  return t;
}

}  // namespace

const Feature* find_feature(Context context, uint16_t keyword) {
  const Table& t = table();
  const auto it = t.features.find((static_cast<uint32_t>(context) << 16) | keyword);
  return it == t.features.end() ? nullptr : &it->second;
}

}  // namespace povc::lower
