// The render IR: a flat, render-ready scene. lower/ fills it in with every default resolved;
// trace/ executes it. No AST pointers: only numbers, indices and source ranges for messages.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "ast/source.h"
#include "trace/shape/shape_hit.h"

namespace povc::ir {

using Vec3 = glm::dvec3;
using Mat4 = glm::dmat4;  // column-major, as GLM: m[col][row]

// The two rule sets of docs/SEMANTICS.md, as data read by the passes and the shader.
enum class Compat { Assignment, Povray37 };

struct Aabb {
  Vec3 lo{0.0};
  Vec3 hi{0.0};
};

// ---- shapes, in their own (object) space ---------------------------------------------------

struct Sphere {
  Vec3 center{0.0};
  double radius = 1;
};
struct Box {
  Vec3 lo{0.0}, hi{1.0};  // sorted per axis
};
struct Cylinder {
  Vec3 base{0.0}, cap{0.0, 1.0, 0.0};
  double radius = 1;
  bool open = false;
};
struct Cone {
  Vec3 base{0.0};
  double base_radius = 1;
  Vec3 cap{0.0, 1.0, 0.0};
  double cap_radius = 0;
  bool open = false;
};
struct Plane {
  Vec3 normal{0.0, 1.0, 0.0};  // unit length
  double distance = 0;         // surface: normal . P = distance
};
// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0; inside where <= 0.
struct Quadric {
  double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0, g = 0, h = 0, i = 0, j = 0;
};
struct Triangle {
  Vec3 p[3];
};
// A smooth triangle's vertex normals, held out of line: the shape variant is as large as its
// largest alternative, and inline they made every object 64 bytes larger. A value like any
// other (copies copy them).
class VertexNormals {
 public:
  VertexNormals() : n_(std::make_unique<std::array<Vec3, 3>>()) {}
  VertexNormals(const Vec3& a, const Vec3& b, const Vec3& c)  // NOLINT: {a, b, c} as the array was
      : n_(std::make_unique<std::array<Vec3, 3>>(std::array<Vec3, 3>{a, b, c})) {}
  VertexNormals(const VertexNormals& o) : n_(std::make_unique<std::array<Vec3, 3>>(*o.n_)) {}
  VertexNormals(VertexNormals&&) noexcept = default;
  VertexNormals& operator=(const VertexNormals& o) {
    if (this != &o) n_ = std::make_unique<std::array<Vec3, 3>>(*o.n_);
    return *this;
  }
  VertexNormals& operator=(VertexNormals&&) noexcept = default;

  const Vec3& operator[](int k) const { return (*n_)[k]; }

 private:
  std::unique_ptr<std::array<Vec3, 3>> n_;  // never null, unless moved from
};

struct SmoothTriangle {
  Vec3 p[3];
  VertexNormals n;
};

// A CSG node: its children (and clipped_by shapes) are objects of their own in Scene::objects,
// marked Object::part so that they are traced only through the node. A difference is an
// intersection with its later children inverted; a union at the top of a scene is never a node
// (lower/ places its children as objects of their own, so the BVH reaches into it).
enum class CsgOp : uint8_t { Union, Intersection, Merge };
struct Csg {
  CsgOp op = CsgOp::Union;
  std::vector<uint32_t> children;  // a crossing of one counts where the op's inside rule allows
  std::vector<uint32_t> clips;     // clipped_by: a crossing counts only inside all of them
  // bounded_by: a ray that starts outside all of them and meets none misses the node
  std::vector<uint32_t> bounds;
};

// Every shape beyond the eight above is described in one place, a file of its own under
// trace/shape/ (its syntax in lower/shape/), and reached through this interface: one virtual
// call per question, small beside what such shapes cost to intersect. The eight keep their
// switch in trace/primitive.h, where a call would be a measurable share of a sphere's test.
// A model is immutable once made and shared by every copy of its object.
struct Function;  // trace/function.h

class ShapeModel {
 public:
  virtual ~ShapeModel() = default;
  // The keyword that makes it (for messages and listings).
  virtual std::string_view keyword() const = 0;
  // Its box in object space; +-infinity everywhere if it has none.
  virtual Aabb bounds() const = 0;
  // The nearest crossing with tmin < t < tmax of the ray o + t d in object space (d not
  // normalised: t is the world distance of a unit world ray).
  virtual bool intersect(const Vec3& o, const Vec3& d, double tmin, double tmax, trace::ShapeHit& hit) const = 0;
  // The outward normal (any length) at the object-space point p of a hit.
  virtual Vec3 normal(const Vec3& p, const trace::ShapeHit& hit) const = 0;
  // Whether an object-space point is inside (for CSG, interiors and `inside()`).
  virtual bool inside(const Vec3& p) const = 0;
  // `--dump-ir`: the shape's line, e.g. "torus major 1 minor 0.25 sturm no".
  virtual std::string describe() const = 0;
  // `--dump-expanded`: the SDL that makes it again, up to its modifiers ("torus { 1, 0.25 sturm").
  virtual std::string sdl() const = 0;
  // Every coordinate and size, for the range checks of lower/ranges.cpp.
  virtual std::vector<double> values() const = 0;
  // The shape for an object placed by `to_world`, for the few shapes whose normals POV-Ray
  // blends in world space (a smooth height_field); null when the placement changes nothing.
  virtual std::shared_ptr<const ShapeModel> placed(const Mat4& /*to_world*/) const { return nullptr; }
  // The user-defined functions it evaluates (an isosurface's), for the listings.
  virtual std::vector<std::shared_ptr<const Function>> functions() const { return {}; }
};
using ModelRef = std::shared_ptr<const ShapeModel>;

using Shape = std::variant<Sphere, Box, Cylinder, Cone, Plane, Quadric, Triangle, SmoothTriangle, Csg, ModelRef>;

// An affine map from object space to world space and back. `identity` lets the tracer skip it.
struct Transform {
  bool identity = true;
  Mat4 to_world{1.0};
  Mat4 to_local{1.0};  // inverse of to_world; normals go to world with transpose(to_local)
};

// An object's transform, held out of line: most objects have none, and inline it would take
// more than half of every object. A value like any other (copies copy it);
// an identity transform is stored as nothing.
class ObjectTransform {
 public:
  ObjectTransform() = default;
  ObjectTransform(const Transform& t) { *this = t; }  // NOLINT: converts, as the inline member did
  ObjectTransform(const ObjectTransform& o) : p_(o.p_ ? std::make_unique<Transform>(*o.p_) : nullptr) {}
  ObjectTransform(ObjectTransform&&) noexcept = default;
  ObjectTransform& operator=(const ObjectTransform& o) {
    if (this != &o) p_ = o.p_ ? std::make_unique<Transform>(*o.p_) : nullptr;
    return *this;
  }
  ObjectTransform& operator=(ObjectTransform&&) noexcept = default;
  ObjectTransform& operator=(const Transform& t) {
    p_ = t.identity ? nullptr : std::make_unique<Transform>(t);
    return *this;
  }

  const Transform& get() const { return p_ ? *p_ : kIdentity; }
  const Transform* operator->() const { return &get(); }

 private:
  static inline const Transform kIdentity{};
  std::unique_ptr<Transform> p_;
};

// ---- surfaces ------------------------------------------------------------------------------

// An object's pigment: its one colour, with the filter and transmit channels, or (`pattern` set)
// a pattern of other pigments, held in Scene::patterns (trace/pigment.h evaluates it).
inline constexpr uint32_t kNoPattern = 0xffffffffu;
struct Pigment {
  Vec3 color{0.0};                // pigment rgb
  double filter = 0;              // pigment f
  double transmit = 0;            // pigment t
  uint32_t pattern = kNoPattern;  // index into Scene::patterns, or a plain colour
};

// POV-Ray 3.7's pigment patterns (trace/pattern.cpp has their definitions).
enum class PatternKind : uint8_t {
  Checker,
  Hexagon,
  Brick,
  Gradient,
  Marble,
  Wood,
  Onion,
  Spherical,
  Cylindrical,
  Planar,
  Radial,
  Boxed,
  Agate,
  Bozo,  // bozo, spotted and bumps are the one noise pattern, with their own default maps
  Granite,
  Leopard,
  Dents,
  Wrinkles,
  Average,  // the pigment_map's pigments averaged, each entry's value its weight
  Function,  // `function { ... }`: a user-defined function's value (trace/function.h)
  ImageMap,      // image_map: the image's own colours (Pattern::image)
  ImagePattern,  // image_pattern: the image's grey, index or alpha as the value (Pattern::image)
  Crackle,  // the distances to the nearest of POV-Ray's random points, one per unit cube
  Cells,    // one random value per unit cube
  Spiral1,
  Spiral2,
  Fractal,  // mandel, julia and magnet: Pattern::fractal says which
  Tiling,   // Pattern::tiling says which of POV-Ray's tilings
};
enum class Wave : uint8_t { Ramp, Triangle, Sine, Scallop, Cubic, Poly };

// `warp { ... }` in a pattern, and the transforms written before one (POV-Ray keeps both in
// one chain: trace/pattern.cpp applies them in order, after the pattern's to_pattern).
enum class WarpKind : uint8_t { Transform, Turbulence, Repeat, BlackHole };
struct Warp {
  WarpKind kind = WarpKind::Transform;
  Mat4 to_local{1.0};  // Transform: the point goes through it
  // Turbulence: the point moved by POV-Ray's DTurbulence times `turbulence`.
  Vec3 turbulence{0.0};
  float lambda = 2.0f, omega = 0.5f;
  int octaves = 6;
  // Repeat: the space between 0 and `width` along `axis` repeated, each copy moved by
  // `offset`, every other one mirrored where `flip` is -1.
  int axis = 0;
  double width = 1;
  Vec3 offset{0.0}, flip{1.0};
  // BlackHole: points within `radius` of `center` pulled towards it (pushed if `inverted`),
  // the more the nearer by (1 - d / radius)^power * strength; repeated every `repeat_vector`.
  Vec3 center{0.0};
  double radius = 1, strength = 1, power = 2;
  bool inverted = false;
  int type = 0;  // POV-Ray moves points only for type 0
  bool repeat = false;
  Vec3 repeat_vector{0.0};
};

// An image mapped onto space (image_map, image_pattern, bump_map), as POV-Ray 3.7 holds it:
// each pixel's colour already decoded to the scene's working gamma, row 0 the image's top.
struct ImagePixel {
  float r = 0, g = 0, b = 0, filter = 0, transmit = 0;
};
struct ImageData {
  int width = 1, height = 1;
  std::vector<ImagePixel> pixels;  // width * height
  // A palette image's indices (POV-Ray's "indexed" images): filter/transmit all do not add to
  // its pixels (they are in its palette), and image_pattern and bump_map may use the index.
  std::vector<uint8_t> indices;  // empty unless indexed
  bool has_alpha = false;        // the file had an alpha channel or transparent palette entries
  std::string source;            // the file as SDL names it, for listings: png "/path/file.png"
};
enum class ImageMapType : uint8_t { Planar = 0, Spherical = 1, Cylindrical = 2, Torus = 5 };
enum class ImageUse : uint8_t { Colour, Index, Alpha };
struct ImageMap {
  std::shared_ptr<const ImageData> data;
  ImageMapType map_type = ImageMapType::Planar;
  int interpolate = 0;  // 0 none, 2 bilinear, 4 normalised distance
  bool once = false;
  ImageUse use = ImageUse::Colour;
  float filter_all = 0, transmit_all = 0;  // added to every pixel of an image without a palette
  // The unit square's size in pixels (`repeat <a, b>` makes it a by b images), and `offset <u, v>`
  // as POV-Ray holds it (-u and -v images, in pixels).
  double width = 1, height = 1;
  double offset_x = 0, offset_y = 0;
};

// crackle's options: the three nearest points' distances weighted by `form`, measured with the
// `metric` (2: Euclid's), each raised by `offset`; `solid` gives each cell one noise value.
struct Crackle {
  Vec3 form{-1.0, 1.0, 0.0};
  double metric = 2, offset = 0;
  bool solid = false;
};

// mandel, julia and magnet: the iteration of z and what the value is where it escapes
// (exterior) or does not within `iterations` (interior).
enum class FractalKind : uint8_t { Mandel, Julia, Magnet1Mandel, Magnet1Julia, Magnet2Mandel, Magnet2Julia };
struct Fractal {
  FractalKind kind = FractalKind::Mandel;
  int iterations = 1;
  int exponent = 2;          // mandel and julia: z^exponent + c, 2 to 33
  double julia_re = 0, julia_im = 0;  // julia's c
  int interior_type = 0, exterior_type = 1;
  double interior_factor = 1, exterior_factor = 1;
};

// One entry of a colour_map or pigment_map (a list's items are entries at 0, 1, 2).
struct PatternMapEntry {
  double value = 0;
  Pigment pigment;  // a plain colour, or a pattern of its own
};

// A patterned pigment: the point (world space) goes through `to_pattern`, then the turbulence;
// the pattern's value, after frequency, phase and wave, picks or blends the map's entries, which
// are evaluated at the same displaced point.
struct Pattern {
  PatternKind kind = PatternKind::Checker;
  bool identity = true;
  Mat4 to_pattern{1.0};
  double frequency = 1, phase = 0, exponent = 1;  // exponent: poly_wave
  Wave wave = Wave::Ramp;
  bool has_turbulence = false;
  Vec3 turbulence{0.0};
  float lambda = 2.0f, omega = 0.5f;
  int octaves = 6;
  int noise_generator = 2;  // 1, 2 or 3 (lower/ writes 0 for "the scene's", resolved at the end)
  Vec3 gradient{1.0, 0.0, 0.0};
  double agate_turb = 1;
  Vec3 brick_size{8.0, 3.0, 4.5};
  double mortar = 0.5;
  std::shared_ptr<const Function> function;  // Function: what it evaluates
  Crackle crackle;
  Fractal fractal;
  int arms = 0;    // spiral1, spiral2
  int tiling = 1;  // 1 to 27; another number is tiling 1
  std::vector<Warp> warps;           // after to_pattern, before the turbulence; the latest written first
  std::vector<PatternMapEntry> map;  // sorted by value, never empty
  std::shared_ptr<const ImageMap> image;  // ImageMap, ImagePattern (and a BumpMap normal's)
};

// A surface normal's pattern (trace/normal.cpp): POV-Ray 3.7's normal-only patterns, each with
// its own formula, or `Slope`: a pigment pattern whose slope, sampled around the point, tilts it.
enum class NormalKind : uint8_t { Bumps, Dents, Wrinkles, Ripples, Waves, Quilted, Slope, BumpMap };

// One entry of a slope_map: at `value`, the surface's height and its slope.
struct SlopeMapEntry {
  double value = 0;
  double height = 0, slope = 0;
};

// One entry of a normal_map (a list pattern's normals are entries at 0, 1, 2).
struct NormalMapEntry {
  double value = 0;
  uint32_t normal = 0;  // index into Scene::normals
};

// normal { PATTERN amount modifiers }: `pattern` holds the transform, turbulence, frequency,
// phase and noise generator (and, for Slope, the pigment pattern itself; its map unused).
struct Normal {
  NormalKind kind = NormalKind::Bumps;
  double amount = 0.5;     // bump_size
  double accuracy = 0.02;  // the distance the slope is sampled at
  bool no_bump_scale = false;
  double control0 = 1, control1 = 1;  // quilted
  Pattern pattern;
  // A normal's way between world and pattern space (to_pattern's inverse transpose, and back).
  glm::dmat3 normal_to_pattern{1.0};
  glm::dmat3 normal_to_world{1.0};
  std::vector<SlopeMapEntry> slope_map;  // empty: the pattern's value as it is
  // Not empty: the pattern's value picks or blends these normals (normal_map, or a list
  // pattern's normals), each applied in this normal's pattern space; `amount` is unused.
  std::vector<NormalMapEntry> normal_map;
};
inline constexpr uint32_t kNoNormal = 0xffffffffu;

// sky_sphere { pigment ... }: the pigments (layered, the first at the bottom) evaluated at the
// direction of a ray that meets nothing, after the sky's inverse transform.
struct SkySphere {
  std::vector<Pigment> pigments;
  Mat4 to_local{1.0};
};

// A finish's items, at POV-Ray's defaults (docs/SEMANTICS.md, Defaults): the one table of them.
struct FinishItems {
  Vec3 ambient{0.1};
  double diffuse = 0.6;
  double brilliance = 1;
  double phong = 0;
  double phong_size = 40;
  double specular = 0;
  double roughness = 0.05;
  double metallic = 0;  // 0 = not metallic; bare `metallic` = 1
  Vec3 reflection{0.0};  // the reflection at grazing angles (POV-Ray's Reflection_Max)
  // reflection { MIN, MAX ... }: the reflection straight on; `reflection C` sets both to C.
  Vec3 reflection_min{0.0};
  double reflection_falloff = 1;
  bool reflection_fresnel = false;  // reflection varies by the Fresnel formula and the ior
  double reflection_exponent = 1;   // 1 / the scene's `exponent`: the reflected colour is raised to it
  double reflection_metallic = 0;   // how much the pigment tints the reflection
  bool conserve_energy = false;     // the transmitted light is scaled by 1 - the reflection
  // irid { amount thickness T turbulence T }: a thin film's interference tints each light's
  // contribution and the reflection.
  double irid = 0;
  double irid_thickness = 0;
  double irid_turbulence = 0;
};

// The rest of an object's surface: its finish, and the ior of its interior. Held once per
// distinct finish and shared by index: a scene's objects mostly differ in their pigments, and a
// whole material per object took more of the IR's memory than the objects themselves.
struct Finish : FinishItems {
  double ior = 1;
};

// Everything the shader needs for a surface, all defaults filled in (docs/SEMANTICS.md, Defaults):
// an object's pigment with its finish.
struct Material : Pigment, Finish {};

// A texture of several layers or a pattern of textures, held in Scene::textures. One layer of
// one colour, finish and normal needs none: an object holds that itself.
inline constexpr uint32_t kNoTexture = 0xffffffffu;

// One layer of a texture: its pigment, finish and normal, as an object's own.
struct TextureLayer {
  Pigment pigment;
  uint32_t finish = 0;          // index into Scene::finishes
  uint32_t normal = kNoNormal;  // index into Scene::normals
};

// A texture as POV-Ray 3.7 shades it: either layers, the top one first, each seen through the
// filter and transmit of those above it; or (`pattern` not empty) a pattern whose map entries
// are whole textures (texture_map, or checker/hexagon/brick of textures), blended as lit.
struct Texture {
  std::vector<TextureLayer> layers;  // the top layer first
  // A texture pattern: the pattern (its map's values used, their pigments not) and, for each of
  // its map's entries, the index of that entry's texture in Scene::textures.
  std::vector<Pattern> pattern;  // empty, or one pattern
  std::vector<uint32_t> entries;
  // The pattern's way for normals from the space it is evaluated in into its own (the inverse
  // transpose of its transforms' linear part) and back: an entry's normals are applied there.
  glm::dmat3 normal_to_pattern{1.0};
  glm::dmat3 normal_to_world{1.0};
};

// Object flags: not seen by camera rays (nor rays refracted from them), not seen in reflections,
// lit from behind as from the front.
inline constexpr uint8_t kNoImage = 1;
inline constexpr uint8_t kNoReflection = 2;
inline constexpr uint8_t kDoubleIlluminate = 4;

struct Object {
  Shape shape;
  ObjectTransform transform;
  Pigment pigment;
  uint32_t finish = 0;  // index into Scene::finishes
  uint32_t normal = kNoNormal;  // index into Scene::normals: the surface normal's pattern, if any
  // Several layers or a texture pattern (Scene::textures), shading the object instead of
  // `pigment` and `normal`; `finish` still holds the object's ior.
  uint32_t texture = kNoTexture;
  bool no_shadow = false;
  uint8_t flags = 0;     // kNoImage, kNoReflection, kDoubleIlluminate
  bool finite = true;    // false for plane and quadric: no bounding box, tested on every ray
  bool inverse = false;  // `inverse`: inside and outside swapped (a difference's later children)
  bool part = false;     // a child or clip of a CSG node: traced only through it
  SourceRange origin;    // where the object was written (its world box: world_bounds())
};

// A light_source as POV-Ray 3.7 keeps it (docs/SEMANTICS.md, Lights). A spotlight's radius and
// falloff are the cosines of its angles; a cylinder light's are distances.
enum class LightKind : uint8_t { Point, Spot, Cylinder };

struct Light {
  Vec3 position{0.0};
  Vec3 color{1.0};
  LightKind kind = LightKind::Point;
  bool shadowless = false;  // POV-Ray's fill light: no shadows, no highlights
  bool parallel = false;    // rays along `direction` (a cylinder light is parallel too)
  Vec3 point_at{0.0, 0.0, 1.0};
  Vec3 direction{0.0, 0.0, 1.0};  // point_at - position, normalised when longer than 1e-10
  double radius = 0, falloff = 0, tightness = 0;
  double fade_distance = 0, fade_power = 0;
  // area_light: size1 x size2 points spread over axis1 and axis2 around the position.
  bool area = false;
  Vec3 axis1{0.0}, axis2{0.0};
  int size1 = 1, size2 = 1;
  int adaptive = 100;  // POV-Ray's default: every point is sampled
  bool circular = false, orient = false;
  bool media_interaction = true, media_attenuation = false;  // read, for media later
  SourceRange origin;
};

// The resolved camera (docs/SEMANTICS.md, Camera):
// ray = location + t * normalize(direction + x0 right + y0 up); orthographic:
// ray = (location + x0 right + y0 up) + t * normalize(direction).
enum class Projection : uint8_t {
  Perspective,
  Orthographic,
  Fisheye,
  UltraWideAngle,
  Omnimax,
  Panoramic,
  Cylinder1,
  Cylinder2,
  Cylinder3,
  Cylinder4,
  Spherical
};

// The camera keyword of a projection ("cylinder 2", ...).
inline const char* projection_name(Projection p) {
  constexpr const char* kNames[] = {"perspective", "orthographic", "fisheye",    "ultra_wide_angle",
                                    "omnimax",     "panoramic",    "cylinder 1", "cylinder 2",
                                    "cylinder 3",  "cylinder 4",   "spherical"};
  return kNames[static_cast<int>(p)];
}

struct Camera {
  Projection projection = Projection::Perspective;
  double angle = 90;                    // fisheye, ultra_wide_angle, cylinder: the field of view
  double h_angle = 360, v_angle = 180;  // spherical
  Vec3 location{0.0};
  Vec3 direction{0.0, 0.0, 1.0};
  Vec3 up{0.0, 1.0, 0.0};
  Vec3 right{1.33, 0.0, 0.0};
};

struct Settings {
  Compat compat = Compat::Assignment;
  Vec3 ambient_light{0.0};
  Vec3 background{0.0};
  int max_depth = 5;
  double min_weight = 1.0 / 255.0;  // also adc_bailout for the transmitted-light test
  // The exponent each clamped channel takes on its way to the file: POV-Ray 3.7's
  // assumed_gamma over the file's gamma (1: linear output, the assignment's rule).
  double output_gamma = 1;
  int number_of_waves = 10;  // global_settings { number_of_waves }: the ripples and waves normals'
  Vec3 irid_wavelength{0.25, 0.18, 0.14};  // global_settings { irid_wavelength }: POV-Ray's defaults
  int noise_generator = 2;                 // the scene's (irid's turbulence uses it)
};

// fog { ... }: constant fog (type 1) or ground fog (type 2, denser below `offset` along `up`,
// thinning over `alt` above it), as POV-Ray's do_fog applies it to every ray but shadow rays.
struct Fog {
  int type = 1;
  double distance = 0;  // 0: no effect
  Vec3 color{0.0};
  double filter = 0, transmit = 0;  // transmit: the least that is let through
  Vec3 up{0.0, 1.0, 0.0};
  double offset = 0, alt = 0;
  // turbulence: the fog's thickness along a ray varies by POV-Ray's turbulence at the ray's
  // midpoint (scaled by `turbulence`), the more the nearer, by up to `turb_depth`.
  bool turbulent = false;
  Vec3 turbulence{0.0};
  double turb_depth = 0.5;
  float lambda = 2.0f, omega = 0.5f;
  int octaves = 6;
  int noise_generator = 0;  // the scene's (lower/ resolves 0 at the end)
};

struct Scene {
  std::vector<Object> objects;
  // (object, medium): objects whose interior is another object's, so that a ray crossing from
  // one into the other stays in the same medium. POV-Ray's union shares its interior with the
  // children that have none this way.
  std::vector<std::pair<uint32_t, uint32_t>> shared_media;
  std::vector<Finish> finishes;
  std::vector<Pattern> patterns;  // the patterned pigments' patterns, indexed by Pigment::pattern
  std::vector<Normal> normals;    // the surfaces' normal patterns, indexed by Object::normal
  std::vector<Texture> textures;  // layered and patterned textures, indexed by Object::texture
  SkySphere sky;                  // no pigments: no sky_sphere
  std::vector<Fog> fogs;
  std::vector<Light> lights;
  Camera camera;
  Settings settings;
};

// An object's finish (a default one if lower/ left a dangling index).
inline const Finish& finish_of(const Scene& scene, const Object& o) {
  static const Finish kDefault;
  return o.finish < scene.finishes.size() ? scene.finishes[o.finish] : kDefault;
}

// `povc --dump-ir`: a stable, readable listing of the IR.
std::string dump(const Scene& scene);
// `povc --dump-expanded`: the scene as plain SDL that POV-Ray and povc read back to the same
// picture (trace/ir_sdl.cpp); `source` names the scene it came from.
std::string print_sdl(const Scene& scene, const std::string& source);

// The box of a shape in its own space; unbounded (+-infinity) for planes and quadrics.
Aabb local_bounds(const Shape& shape);
// An object's box in world space: the 8 corners of its local box through to_world (trace/bounds.cpp).
// A CSG node has no box of its own: unbounded here, and the scene's form below is the one to ask.
Aabb world_bounds(const Object& object);
// The world box of scene.objects[k], CSG nodes' from their children (an intersection's is the
// overlap of its children's boxes); unbounded (+-infinity) where no box holds it.
Aabb world_bounds(const Scene& scene, uint32_t k);
inline bool is_bounded(const Aabb& b) { return std::isfinite(b.lo.x) && std::isfinite(b.hi.x); }

}  // namespace povc::ir
