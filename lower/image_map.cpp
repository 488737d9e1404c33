// The image blocks of image_map, image_pattern and bump_map, with POV-Ray 3.7.0.10's meaning
// (its Parse_Image, Parse_Image_Map, Parse_Image_Pattern, Parse_Bump_Map): the file's type and
// name, an optional `gamma`, then the block's options. The file is found as #include finds
// files, read once per scene (trace/image_read.h), and its colours decoded as POV-Ray does:
// to the scene's working gamma for image_map, left as stored for image_pattern and bump_map
// unless the block says `gamma`.
#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/image_file.h"
#include "lower/interp.h"

namespace povc::lower {

using grammar::kw;

namespace {

// A transfer curve: sRGB's, or a power law with its decoding gamma.
struct Curve {
  bool srgb = false;
  double gamma = 1;  // decoding exponent: linear = encoded ^ gamma
  double decode(double v) const {
    if (srgb) return v < 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    return gamma == 1 ? v : std::pow(v, gamma);
  }
  double encode(double v) const {
    if (srgb) return v < 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    return gamma == 1 ? v : std::pow(v, 1 / gamma);
  }
};

// How a sample becomes a colour channel: through the file's curve to linear, then into the
// working gamma; `none` keeps the stored value (POV-Ray without gamma correction).
struct Transcode {
  bool none = true;
  Curve file, working;
  float operator()(double v) const {
    if (none) return static_cast<float>(v);
    return static_cast<float>(working.encode(file.decode(v)));
  }
};

double grey_sum(float v) { return v * 0.297f + v * 0.589f + v * 0.114f; }

}  // namespace

// POV-Ray's decoding rule for the block: `correct` for image_map (colour), not for image_pattern
// and bump_map (data); `given` the block's own `gamma`.
static Transcode transcoding(const trace::DecodedImage& img, bool correct, const std::optional<Curve>& given,
                             std::optional<double> assumed, bool mode36, double version) {
  Transcode t;
  // The scene's gamma mode: assumed_gamma written (3.6's rule before #version 3.7), or implied 1.0
  // for a 3.7 scene, or none at all.
  const bool implied = !assumed && version >= 3.7;
  const bool any_mode = assumed || implied;
  const Curve working{false, assumed ? *assumed : 1.0};
  std::optional<Curve> fallback;  // the default for a file that says nothing
  if (given) {
    t.none = false;
    fallback = *given;
    t.working = correct && any_mode ? working : Curve{};
  } else {
    if (!correct || !any_mode) return t;
    // POV-Ray 3.7.0.10 takes a PGM's or PPM's samples as they are (measured: a P6 file's levels
    // come out unchanged under assumed_gamma 1.0).
    if (img.source == trace::DecodedImage::Source::Pnm) return t;
    t.none = false;
    t.working = working;
    if (mode36 && assumed) fallback = working;
  }
  using G = trace::DecodedImage::FileGamma;
  if (given)
    t.file = *given;
  else if (img.file_gamma == G::Srgb)
    t.file = Curve{true, 1};
  else if (img.file_gamma == G::Power)
    t.file = Curve{false, 1 / img.encoding_gamma};
  else
    t.file = fallback ? *fallback : Curve{true, 1};
  return t;
}

std::shared_ptr<const ir::ImageMap> Interpreter::read_image_block(ImageBlock block, double* bump_size,
                                                                  std::optional<Unsupported>& unsupported) {
  const char* name = block == ImageBlock::Map ? "image_map" : block == ImageBlock::Pattern ? "image_pattern" : "bump_map";
  const Tok open = open_block(name);
  const Tok first = peek();
  const ImageType* type = nullptr;
  if (first.is_kw(kw("function"))) {
    if (!unsupported) unsupported = Unsupported{fmt::format("'{} {{ function ... }}'", name), first.range, {}};
    skip_block_rest();
    return nullptr;
  }
  // A type keyword, or else a string expression (concat, str, ...) naming a file with an extension.
  if (first.is(ast::TokenKind::Keyword) && (type = image_type_named(first.text))) skip();
  const Tok name_tok = peek();
  const std::string file = read_string(fmt::format("the name of the {}'s image file (a string)", name));
  if (!type) type = image_type_of_file(file);
  if (!type)
    fail(name_tok.range,
         fmt::format("povc cannot tell the type of the image '{}': write png, jpeg, pgm, ppm or tga before it", file));
  if (!type->readable) {
    if (!unsupported)
      unsupported = Unsupported{fmt::format("a '{}' image in {}", type->word, name), first.range, {}};
    skip_block_rest();
    return nullptr;
  }
  auto map = std::make_shared<ir::ImageMap>();
  std::optional<Curve> given;
  struct PaletteEdit {
    SourceRange at;
    int index;  // -1: all
    bool filter;
    double value;
  };
  std::vector<PaletteEdit> edits;
  std::pair<double, double> repeat{1, 1}, offset{0, 0};
  for (;;) {
    const Tok t = peek();
    if (t.is_punct('}')) break;
    if (t.is_end()) fail_unclosed(open, name);
    if (accept_kw(kw("gamma"))) {
      if (accept_kw(kw("srgb"))) {
        given = Curve{true, 1};
      } else {
        const Tok at = peek();
        const double g = read_float("the image's gamma (a float, or srgb)");
        if (!(g > 0)) fail(at.range, fmt::format("the image's gamma must be positive, not {}", g));
        given = Curve{false, g};
      }
    } else if (accept_kw(kw("once"))) {
      map->once = true;
    } else if (accept_kw(kw("interpolate"))) {
      const Tok at = peek();
      const double v = read_float("the interpolation (2 bilinear, 3 bicubic or 4 normalised distance)");
      const int i = static_cast<int>(v);
      if (i != 2 && i != 3 && i != 4 && !(i == 0 && block != ImageBlock::Map))
        fail(at.range, fmt::format("the interpolation is 2, 3 or 4, not {}", v),
             "POV-Ray 3.7 stops at any other (\"Invalid interpolate value\")");
      map->interpolate = i;
    } else if (accept_kw(kw("map_type"))) {
      const Tok at = peek();
      const double v = read_float("the map type (0 planar, 1 spherical, 2 cylindrical or 5 torus)");
      const int m = static_cast<int>(v);
      if (m != 0 && m != 1 && m != 2 && m != 5) {
        if (block == ImageBlock::Map)
          fail(at.range, fmt::format("the map_type is 0, 1, 2 or 5, not {}", v),
               "POV-Ray 3.7 stops at any other (\"Invalid map_type value\")");
        warning(at.range, fmt::format("map_type {} is not one POV-Ray has: the image is mapped flat (0)", v));
        map->map_type = ir::ImageMapType::Planar;
      } else {
        map->map_type = static_cast<ir::ImageMapType>(m);
      }
    } else if (accept_kw(kw("use_color")) || accept_kw(kw("use_colour"))) {
      map->use = ir::ImageUse::Colour;
    } else if (accept_kw(kw("use_index"))) {
      map->use = ir::ImageUse::Index;
    } else if (t.is_kw(kw("use_alpha"))) {
      if (block != ImageBlock::Pattern)
        fail(t.range, fmt::format("'use_alpha' is not an option of {}: only image_pattern takes it", name),
             "an image_map uses the file's alpha channel by itself");
      skip();
      map->use = ir::ImageUse::Alpha;
    } else if (t.is_kw(kw("bump_size")) && bump_size) {
      skip();
      *bump_size = read_float("the bump_size (a float)");
    } else if (block == ImageBlock::Map && (t.is_kw(kw("filter")) || t.is_kw(kw("transmit")))) {
      skip();
      const bool filter = t.is_kw(kw("filter"));
      if (accept_kw(kw("all"))) {
        edits.push_back({t.range, -1, filter, read_float(fmt::format("the {} of every pixel (a float)", t.text))});
      } else {
        const Tok at = peek();
        const double index = read_float(fmt::format("the palette index whose {} is given (a float)", t.text));
        accept_punct(',');
        edits.push_back({at.range, static_cast<int>(index + 0.01), filter,
                         read_float(fmt::format("the {} of the palette entry (a float)", t.text))});
      }
    } else if (accept_kw(kw("repeat"))) {
      const Tok at = peek();
      const Vec3 r = read_vector("the number of images across and up the unit square (<u, v>)");
      if (!(r.x > 0 && r.y > 0))
        fail(at.range, "the repeat must be positive both ways", "POV-Ray 3.7 stops at \"Zero or Negative Image Repeat Vector\"");
      repeat = {r.x, r.y};
    } else if (accept_kw(kw("offset"))) {
      const Vec3 o = read_vector("the image's offset in images (<u, v>)");
      offset = {o.x, o.y};
    } else if (t.is_kw(kw("premultiplied"))) {
      if (!unsupported) unsupported = Unsupported{fmt::format("'{}' in {}", t.text, name), t.range, {}};
      skip_block_rest();
      return nullptr;
    } else {
      fail(t.range, fmt::format("unexpected {} in {}: expected an option or '}}' to close it", describe(t), name),
           block == ImageBlock::Map ? "image_map takes gamma, once, interpolate, map_type, filter and transmit"
                                    : "");
    }
  }
  expect_closing('}', open, fmt::format("expected '}}' to close the {}", name));
  // The file, read once per scene.
  const std::filesystem::path path = find_input(file, name_tok.range, fmt::format("image of the {}", name));
  std::shared_ptr<const trace::DecodedImage>& cached = decoded_images_[fmt::format("{}:{}", type->word, path.string())];
  if (!cached) {
    auto img = std::make_shared<trace::DecodedImage>();
    std::string problem;
    if (!trace::read_image_file(path.string(), type->kind, *img, problem))
      fail(name_tok.range, fmt::format("cannot read the {}'s image '{}': {}", name, path.string(), problem));
    cached = std::move(img);
  }
  const trace::DecodedImage& img = *cached;
  const Transcode decode = transcoding(img, block == ImageBlock::Map, given, assumed_gamma_, gamma_mode_36_, version_);

  auto data = std::make_shared<ir::ImageData>();
  data->width = img.width;
  data->height = img.height;
  data->source = fmt::format("{} \"{}\"", type->word, path.string());
  data->pixels.resize(static_cast<size_t>(img.width) * img.height);
  const double m = img.max_value;
  using L = trace::DecodedImage::Layout;
  if (img.layout == L::Palette) {
    // Indexed: filter and transmit go to the palette's entries, replacing the alpha's transmit.
    std::vector<ir::ImagePixel> palette(std::max<size_t>(img.palette.size(), 1));
    for (size_t k = 0; k < img.palette.size(); ++k) {
      const auto& c = img.palette[k];
      palette[k] = {decode(c[0] / 255.0), decode(c[1] / 255.0), decode(c[2] / 255.0), 0.0f,
                    1.0f - static_cast<float>(c[3]) / 255.0f};
      if (c[3] < 255) data->has_alpha = true;
    }
    for (const PaletteEdit& e : edits) {
      if (e.index >= static_cast<int>(img.palette.size()) || e.index < -1)
        fail(e.at, fmt::format("the image has no palette entry {} (it has {})", e.index, img.palette.size()));
      for (size_t k = 0; k < palette.size(); ++k)
        if (e.index == -1 || static_cast<int>(k) == e.index)
          (e.filter ? palette[k].filter : palette[k].transmit) = static_cast<float>(e.value);
    }
    data->indices.resize(data->pixels.size());
    for (size_t k = 0; k < data->pixels.size(); ++k) {
      const unsigned index = img.samples[k];
      data->indices[k] = static_cast<uint8_t>(index);
      data->pixels[k] = index < palette.size() ? palette[index] : ir::ImagePixel{};
    }
  } else {
    for (const PaletteEdit& e : edits) {
      if (e.index != -1)
        fail(e.at, "filter and transmit of one palette entry need an image with a palette",
             "write 'filter all F' or 'transmit all T' for an image without one");
      (e.filter ? map->filter_all : map->transmit_all) = static_cast<float>(e.value);
    }
    data->has_alpha = img.alpha;
    const int channels = img.channels();
    for (size_t k = 0; k < data->pixels.size(); ++k) {
      const uint16_t* s = img.samples.data() + k * channels;
      ir::ImagePixel& p = data->pixels[k];
      if (img.layout == L::Grey) {
        float g = decode(s[0] / m);
        // POV-Ray keeps an 8-bit grey PNG as 8-bit grey made from its decoded grey palette.
        if (img.grey_png8 && !img.alpha && s[0] < 255)
          g = static_cast<float>(static_cast<unsigned>(static_cast<float>(grey_sum(g)) * 255.0f)) / 255.0f;
        p.r = p.g = p.b = g;
      } else {
        p.r = decode(s[0] / m);
        p.g = decode(s[1] / m);
        p.b = decode(s[2] / m);
      }
      if (img.alpha) p.transmit = 1.0f - static_cast<float>(s[channels - 1] / m);
    }
  }
  map->width = img.width * repeat.first;
  map->height = img.height * repeat.second;
  map->offset_x = -offset.first * img.width;
  map->offset_y = -offset.second * img.height;
  map->data = std::move(data);
  return map;
}

}  // namespace povc::lower
