// height_field { [png|pgm|ppm|tga|...] "file" [smooth] [water_level W] modifiers }, as POV-Ray 3.7
// reads it: the image's type from its keyword or else from the file's extension, the file found
// as #include finds files, `smooth` and `water_level` only right after the image.
// `height_field { function W, H { ... } }` waits for functions and is reported as missing.
#include "trace/shape/height_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"
#include "lower/image_file.h"
#include "trace/height_image.h"

namespace povc::lower {
namespace {

using grammar::kw;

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
    // Its size and body are passed over; the options after it are read as usual.
    r.unsupported("'height_field { function ... }' (functions)", first.range);
    in.skip();
    for (int guard = 0; guard < 10000 && !in.at_punct('{') && !in.at_punct('}') && !in.peek().is_end();
         ++guard)
      in.skip();
    if (in.at_punct('{')) in.skip_balanced();
    read_options(r);
    return trace::make_height_field({2, 2, {0, 0, 0, 0}}, false, 0, "function");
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
