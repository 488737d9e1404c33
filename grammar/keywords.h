// The reserved words of POV-Ray 3.7 and its directives, each with a small integer id, and the
// nearest-keyword suggestion. The list is POV-Ray 3.7.0.10's own: each word here is one that it
// refuses as a #declare name (the reference manual's keyword list, less the words it does not
// in fact reserve, such as `albedo` and `image_width`, plus `ifndef` and `steps`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace povc::grammar {

namespace detail {
inline constexpr std::array<std::string_view, 488> kReserved{
    "aa_level", "aa_threshold", "abs", "absorption", "accuracy", "acos", "acosh", "adaptive",
    "adc_bailout", "agate", "agate_turb", "all", "all_intersections", "alpha", "altitude",
    "always_sample", "ambient", "ambient_light", "angle", "aoi", "aperture", "append", "arc_angle",
    "area_illumination", "area_light", "array", "asc", "ascii", "asin", "asinh", "assumed_gamma",
    "atan", "atan2", "atanh", "autostop", "average", "b_spline", "background", "bezier_spline",
    "bicubic_patch", "bitwise_and", "bitwise_or", "bitwise_xor", "black_hole", "blob", "blue",
    "blur_samples", "bokeh", "bounded_by", "box", "boxed", "bozo", "break", "brick", "brick_size",
    "brightness", "brilliance", "bump_map", "bump_size", "bumps", "camera", "case", "caustics", "ceil",
    "cells", "charset", "checker", "chr", "circular", "clipped_by", "clock", "clock_on", "collect",
    "color", "color_map", "colour", "colour_map", "component", "composite", "concat", "cone",
    "confidence", "conic_sweep", "conserve_energy", "contained_by", "control0", "control1", "coords",
    "cos", "cosh", "count", "crackle", "crand", "cube", "cubic", "cubic_spline", "cubic_wave",
    "cutaway_textures", "cylinder", "cylindrical", "datetime", "debug", "declare", "default",
    "defined", "degrees", "density", "density_file", "density_map", "dents", "deprecated", "df3",
    "difference", "diffuse", "dimension_size", "dimensions", "direction", "disc", "dispersion",
    "dispersion_samples", "dist_exp", "distance", "div", "double_illuminate", "eccentricity", "else",
    "elseif", "emission", "end", "error", "error_bound", "evaluate", "exp", "expand_thresholds",
    "exponent", "exterior", "extinction", "face_indices", "facets", "fade_color", "fade_colour",
    "fade_distance", "fade_power", "falloff", "falloff_angle", "false", "fclose", "file_exists",
    "filter", "finish", "fisheye", "flatness", "flip", "floor", "focal_point", "fog", "fog_alt",
    "fog_offset", "fog_type", "fopen", "for", "form", "frequency", "fresnel", "function", "gamma",
    "gather", "gif", "global_lights", "global_settings", "gradient", "granite", "gray",
    "gray_threshold", "green", "height_field", "hexagon", "hf_gray_16", "hierarchy", "hollow",
    "hypercomplex", "if", "ifdef", "iff", "ifndef", "image_map", "image_pattern", "importance",
    "include", "inside", "inside_vector", "int", "interior", "interior_texture", "internal",
    "interpolate", "intersection", "intervals", "inverse", "ior", "irid", "irid_wavelength",
    "isosurface", "jitter", "jpeg", "julia", "julia_fractal", "lambda", "lathe", "leopard",
    "light_group", "light_source", "linear_spline", "linear_sweep", "ln", "load_file", "local",
    "location", "log", "look_at", "looks_like", "low_error_factor", "macro", "magnet", "major_radius",
    "mandel", "map_type", "marble", "material", "material_map", "matrix", "max", "max_extent",
    "max_gradient", "max_intersections", "max_iteration", "max_sample", "max_trace", "max_trace_level",
    "maximum_reuse", "media", "media_attenuation", "media_interaction", "merge", "mesh", "mesh2",
    "metallic", "method", "metric", "min", "min_extent", "minimum_reuse", "mm_per_unit", "mod",
    "mortar", "natural_spline", "nearest_count", "no", "no_bump_scale", "no_image", "no_radiosity",
    "no_reflection", "no_shadow", "noise_generator", "normal", "normal_indices", "normal_map",
    "normal_vectors", "now", "number_of_waves", "object", "octaves", "off", "offset", "omega",
    "omnimax", "on", "once", "onion", "open", "orient", "orientation", "orthographic", "ovus",
    "panoramic", "parallel", "parametric", "pass_through", "pattern", "pavement", "perspective", "pgm",
    "phase", "phong", "phong_size", "photons", "pi", "pigment", "pigment_map", "pigment_pattern",
    "planar", "plane", "png", "point_at", "poly", "poly_wave", "polygon", "polynomial", "pot", "pow",
    "ppm", "precision", "precompute", "premultiplied", "pretrace_end", "pretrace_start", "prism",
    "prod", "projected_through", "pwr", "quadratic_spline", "quadric", "quartic", "quaternion",
    "quick_color", "quick_colour", "quilted", "radial", "radians", "radiosity", "radius", "rainbow",
    "ramp_wave", "rand", "range", "ratio", "read", "reciprocal", "recursion_limit", "red",
    "reflection", "reflection_exponent", "refraction", "render", "repeat", "rgb", "rgbf", "rgbft",
    "rgbt", "right", "ripples", "rotate", "roughness", "samples", "save_file", "scale", "scallop_wave",
    "scattering", "seed", "select", "shadowless", "sin", "sine_wave", "sinh", "sint16be", "sint16le",
    "sint32be", "sint32le", "sint8", "size", "sky", "sky_sphere", "slice", "slope", "slope_map",
    "smooth", "smooth_triangle", "solid", "sor", "spacing", "specular", "sphere", "sphere_sweep",
    "spherical", "spiral1", "spiral2", "spline", "split_union", "spotlight", "spotted", "sqr", "sqrt",
    "square", "srgb", "srgbf", "srgbft", "srgbt", "statistics", "steps", "str", "strcmp", "strength",
    "strlen", "strlwr", "strupr", "sturm", "substr", "subsurface", "sum", "superellipsoid", "switch",
    "sys", "t", "tan", "tanh", "target", "text", "texture", "texture_list", "texture_map", "tga",
    "thickness", "threshold", "tiff", "tightness", "tile2", "tiles", "tiling", "tolerance", "toroidal",
    "torus", "trace", "transform", "translate", "translucency", "transmit", "triangle",
    "triangle_wave", "triangular", "true", "ttf", "turb_depth", "turbulence", "type", "u", "u_steps",
    "uint16be", "uint16le", "uint8", "ultra_wide_angle", "undef", "union", "up", "use_alpha",
    "use_color", "use_colour", "use_index", "utf8", "uv_indices", "uv_mapping", "uv_vectors", "v",
    "v_steps", "val", "variance", "vaxis_rotate", "vcross", "vdot", "version", "vertex_vectors",
    "vlength", "vnormalize", "vrotate", "vstr", "vturbulence", "warning", "warp", "water_level",
    "waves", "while", "width", "wood", "wrinkles", "write", "x", "y", "yes", "z",
};

// The legacy `#max_intersections` and `#max_trace_level` are among them (POV-Ray warns).
inline constexpr std::array<std::string_view, 30> kDirectives{
    "break", "case", "debug", "declare", "default", "else", "elseif", "end", "error", "fclose",
    "fopen", "for", "if", "ifdef", "ifndef", "include", "local", "macro", "max_intersections",
    "max_trace_level", "range", "read", "render", "statistics", "switch", "undef", "version",
    "warning", "while", "write"};

template <size_t N>
consteval uint16_t index_of(const std::array<std::string_view, N>& list, std::string_view word) {
  size_t lo = 0, hi = N;
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (list[mid] < word) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  // A word that is not in the list does not compile: this throw is not a constant expression.
  if (lo == N || list[lo] != word) throw "not in the list";
  return static_cast<uint16_t>(lo);
}
}  // namespace detail

inline constexpr size_t kKeywordCount = detail::kReserved.size();
inline constexpr size_t kDirectiveCount = detail::kDirectives.size();

// The id of a reserved word, checked when compiled: `case kw("sphere"):`.
consteval uint16_t kw(std::string_view word) { return detail::index_of(detail::kReserved, word); }
// The id of a directive word (`dir("if")`).
consteval uint16_t dir(std::string_view word) { return detail::index_of(detail::kDirectives, word); }

// The id of `word` if it is reserved.
std::optional<uint16_t> find_keyword(std::string_view word);
// The id of a directive's word (after '#') if it is one.
std::optional<uint16_t> find_directive(std::string_view word);

inline std::string_view keyword_text(uint16_t id) { return detail::kReserved[id]; }
inline std::string_view directive_text(uint16_t id) { return detail::kDirectives[id]; }
inline std::span<const std::string_view> all_keywords() { return detail::kReserved; }
inline std::span<const std::string_view> all_directives() { return detail::kDirectives; }

// The keyword in `candidates` nearest to `word` by edit distance, if it is near enough to be a
// plausible slip (at most a third of the word's length, at least one edit); failing that, the
// shortest keyword that a word of three or more letters abbreviates (`max_trace`).
std::optional<std::string_view> nearest_keyword(std::string_view word,
                                                std::span<const std::string_view> candidates);

}  // namespace povc::grammar
