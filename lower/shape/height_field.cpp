// height_field { [png|pgm|ppm|tga|...] "file" [smooth] [water_level W] modifiers }, as POV-Ray 3.7
// reads it: the image's type from its keyword or else from the file's extension, the file found
// as #include finds files, `smooth` and `water_level` only right after the image.
// `height_field { function W, H { ... } }`: a W x H image of the function's values (a pigment
// function's grey), as POV-Ray 3.7 makes one.
#include "trace/shape/height_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"
#include "lower/image_file.h"
#include "trace/function.h"
#include "trace/height_image.h"

namespace povc::lower {
namespace {

using grammar::kw;

// POV-Ray's function image: pixel (i, j), row 0 at the top, is f(i / (W - 1), j / (H - 1), 0)
// (a pigment function's grey in single precision), its height that times 65535 truncated to 16
// bits as C converts it (1.5 wraps to 32766, -0.5 to 32769; measured against POV-Ray 3.7.0.10).
trace::HeightGrid function_heights(const ir::Function& f, int w, int h) {
  trace::HeightGrid grid{w, h, std::vector<uint16_t>(static_cast<size_t>(w) * static_cast<size_t>(h))};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double args[3] = {static_cast<double>(i) / (w - 1), static_cast<double>(j) / (h - 1), 0.0};
      float v;
      if (f.kind == ir::FunctionKind::Pigment) {
        const std::array<double, 5> c = ir::evaluate_colour(f, args);
        v = static_cast<float>(c[0]) * 0.297f + static_cast<float>(c[1]) * 0.589f + static_cast<float>(c[2]) * 0.114f;
      } else {
        v = static_cast<float>(ir::evaluate(f, args));
      }
      const float scaled = v * 65535.0f;
      const int64_t whole = std::isfinite(scaled) && std::abs(scaled) < 9e18f ? static_cast<int64_t>(scaled) : 0;
      grid.heights[static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i)] =
          static_cast<uint16_t>(whole);
    }
  return grid;
}

struct Options {
  bool smooth = false;
  double water = 0;
};

// `smooth` and `water_level W`, in any order, right after the image.
Options read_options(ShapeReader& r) {
  Interpreter& in = r.in();
  Options o;
  for (int guard = 0; guard < 1000; ++guard) {
    if (in.accept_kw(kw("smooth"))) {
      o.smooth = true;
    } else if (in.at_kw(kw("water_level"))) {
      in.skip();
      o.water = r.flt("the water level of the height field (a float, 0 to 1)");
    } else {
      break;
    }
  }
  return o;
}

ir::ModelRef read_height_field(ShapeReader& r) {
  Interpreter& in = r.in();
  const Tok first = in.peek();
  if (first.is_kw(kw("function"))) {
    in.skip();
    const int w = r.count("the function image's width (a whole number, 2 or more)", 2, 1 << 15);
    const int h = r.count("the function image's height (a whole number, 2 or more)", 2, 1 << 15);
    std::optional<Unsupported> lacking;
    const std::shared_ptr<const ir::Function> f = in.read_function(first, lacking);
    if (lacking) r.unsupported(lacking->feature, lacking->where);
    const Options o = read_options(r);
    if (!f || r.standin()) return trace::make_height_field({2, 2, {0, 0, 0, 0}}, false, 0, "function");
    if (f->params.size() > 3)
      r.reject(first.range, fmt::format("a height field's function is given x, y and z: this one takes {} parameters",
                                        f->params.size()));
    if (r.rejected()) return nullptr;
    return trace::make_height_field(function_heights(*f, w, h), o.smooth, o.water, fmt::format("function {}, {}", w, h),
                                    f);
  }
  const ImageType* type = nullptr;
  if (first.is(ast::TokenKind::Keyword)) {
    type = image_type_named(first.text);
    if (!type)
      in.fail(first.range,
              fmt::format("expected the image of the height field but found {}", in.describe(first)),
              "write height_field { png \"file.png\" } (or pgm, ppm, tga, jpeg, gif, tiff, ...)");
    in.skip();
  }
  const Tok name_tok = in.peek();
  const std::string name = in.read_string("the name of the height field's image file (a string)");
  if (!type) type = image_type_of_file(name);
  if (!type)
    r.reject(name_tok.range,
             fmt::format("povc cannot tell the type of the image '{}': write png, jpeg, pgm, ppm or tga before it",
                         name));
  const auto [smooth, water] = read_options(r);
  if (r.rejected()) return nullptr;
  if (!type->readable) {
    r.unsupported(fmt::format("height_field from a '{}' image", type->word), first.range);
    return trace::make_height_field({2, 2, {0, 0, 0, 0}}, false, 0, "unread");
  }
  if (r.standin()) return trace::make_height_field({2, 2, {0, 0, 0, 0}}, false, 0, "standin");
  const std::filesystem::path path = in.find_input(name, name_tok.range, "image of the height field");
  trace::HeightGrid grid;
  std::string problem;
  if (!trace::read_height_image(path.string(), type->kind, grid, problem)) {
    r.reject(name_tok.range,
             fmt::format("cannot read the height field's image '{}': {}", path.string(), problem));
    return nullptr;
  }
  return trace::make_height_field(std::move(grid), smooth, water, fmt::format("{} \"{}\"", type->word, name));
}

}  // namespace

extern const ShapeSyntax kHeightFieldSyntax{
    kw("height_field"),
    "a height field is made from an image: height_field { png \"heights.png\" [smooth] [water_level 0.1] }",
    read_height_field};

}  // namespace povc::lower
