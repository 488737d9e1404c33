// text { ttf "font.ttf" "string" thickness, offset } and text { internal N "string" ... }, as
// POV-Ray 3.7 reads them. The font is searched like an #include file (a name without .ttf is
// tried with it first, as POV-Ray does); POV-Ray's built-in fonts 0-3 are the four fonts of its
// include folder, read from there.
#include "trace/shape/text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grammar/keywords.h"
#include "lower/builtins.h"
#include "lower/files.h"
#include "lower/shape/font.h"
#include "lower/shape/shape_syntax.h"
#include "lower/transform.h"

namespace povc::lower {
namespace {

using grammar::kw;
namespace fs = std::filesystem;

constexpr const char* kHelp =
    "text { ttf \"timrom.ttf\" \"Hello\" 1, 0 } or text { internal 1 \"Hello\" 1, 0 }";
// POV-Ray's built-in fonts, by number; another number is font 0.
constexpr const char* kInternalFonts[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf"};

std::string sdl_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool has_font_extension(const std::string& name) {
  std::string ext = fs::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".ttf" || ext == ".ttc";
}

// The font file: the name with .ttf added (when it has no font extension), then as written, in
// each folder an #include looks in.
std::optional<fs::path> find_font(Interpreter& in, const std::string& name, std::vector<fs::path>& tried) {
  if (!has_font_extension(name)) {
    std::vector<fs::path> same_folders;  // the folders are listed once, by the second search
    if (auto p = find_include(name + ".ttf", in.current_file(), in.options(), same_folders)) return p;
  }
  return find_include(name, in.current_file(), in.options(), tried);
}

std::string listed(const std::vector<fs::path>& folders) {
  std::string out;
  for (const fs::path& f : folders) out += (out.empty() ? "" : ", ") + f.string();
  return out.empty() ? "no folder" : out;
}

std::string shown(uint32_t code) {
  if (code >= 0x21 && code < 0x7f) return fmt::format("'{}'", static_cast<char>(code));
  return fmt::format("code {}", code);
}

// The code points of UTF-8 text, up to U+FFFF; false if some bytes were not such a character.
bool utf8_codes(const std::string& text, std::vector<uint32_t>& codes) {
  bool all = true;
  for (size_t i = 0; i < text.size();) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    const int extra = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xe ? 2 : (b >> 3) == 0x1e ? 3 : -1;
    uint32_t code = extra == 0 ? b : extra == 1 ? (b & 0x1f) : extra == 2 ? (b & 0x0f) : (b & 0x07);
    bool ok = extra >= 0 && i + static_cast<size_t>(extra) < text.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const unsigned char c = static_cast<unsigned char>(text[i + k]);
      ok = (c & 0xc0) == 0x80;
      code = code << 6 | (c & 0x3f);
    }
    if (ok && code <= 0xffff) {
      codes.push_back(code);
    } else {
      all = false;
    }
    i += ok ? static_cast<size_t>(extra) + 1 : 1;
  }
  return all;
}

ir::ModelRef read_text(ShapeReader& r) {
  Interpreter& in = r.in();
  const Tok kind = r.peek();
  std::string font_name, font_sdl;
  Tok font_tok = kind;
  fs::path font_path;
  if (in.accept_kw(kw("ttf"))) {
    font_tok = r.peek();
    font_name = builtins::to_c_string(in.read_string("the name of the font file (a string)"));
    font_sdl = "ttf " + sdl_string(font_name);
  } else if (in.accept_kw(kw("internal"))) {
    font_tok = r.peek();
    const double n = in.read_float("the number of a built-in font (0 to 3)");
    int k = std::isfinite(n) ? static_cast<int>(n) : 0;
    if (k < 0 || k > 3) {
      in.warning(font_tok.range,
                 fmt::format("there is no built-in font {}: POV-Ray takes font 0 (povlogo.ttf)", n));
      k = 0;
    }
    font_name = kInternalFonts[k];
    font_sdl = fmt::format("internal {}", k);
  } else {
    in.fail(kind.range,
            fmt::format("expected ttf or internal after 'text {{' but found {}", Interpreter::describe(kind)),
            kHelp);
  }
  in.accept_punct(',');
  const Tok string_tok = in.peek();
  const std::string text = in.read_string("the string of the text (a string)");
  in.accept_punct(',');
  const Tok thick_tok = r.peek();
  const double thickness = r.flt("the thickness of the text (a float)");
  const Tok offset_tok = r.peek();
  const Vec3 offset = r.vec("the offset between the characters (a vector)");
  if (r.standin()) return trace::make_text({}, 1, "text { internal 1 \"\" 1, 0", "text (stand-in)");

  // The font.
  std::vector<fs::path> tried;
  std::optional<fs::path> found;
  if (font_sdl.starts_with("internal")) {
    if (auto folder = standard_include_folder(); folder && fs::is_regular_file(*folder / font_name))
      found = *folder / font_name;
    if (!found) {
      r.reject(font_tok.range,
               fmt::format("povc reads POV-Ray's built-in font {} from {} in POV-Ray's include "
                           "folder, which is not there",
                           font_sdl.substr(9), font_name))
          .with_help("POV-Ray's fonts come with Debian's povray-includes package");
      return nullptr;
    }
  } else {
    found = find_font(in, font_name, tried);
    if (!found) {
      Diagnostic& d = r.reject(font_tok.range, fmt::format("cannot find the font file '{}'", font_name));
      d.with_help(fmt::format("looked in {}", listed(tried)));
      if (!standard_include_folder())
        d.with_help(
            "POV-Ray's fonts (timrom.ttf, cyrvetic.ttf, crystal.ttf, povlogo.ttf) come with Debian's "
            "povray-includes package");
      return nullptr;
    }
  }
  std::string problem;
  const std::shared_ptr<const Font> font = load_font(*found, problem);
  if (!font) {
    r.reject(font_tok.range, fmt::format("cannot read the font '{}': {}", found->string(), problem));
    return nullptr;
  }
  in.add_input(*found);

  // The characters (povc holds a string as UTF-8): under POV-Ray's default charset (ascii) one
  // above 127 is a space; under utf8 POV-Ray keeps the characters up to U+FFFF. A NUL ends it.
  std::vector<uint32_t> codes;
  const bool undecoded = !utf8_codes(text, codes);
  if (auto nul = std::find(codes.begin(), codes.end(), 0u); nul != codes.end()) codes.erase(nul, codes.end());
  bool replaced = false;
  if (!in.utf8_strings() && in.version() >= 3.5) {
    for (uint32_t& c : codes) {
      if (c > 127) {
        replaced = true;
        c = ' ';
      }
    }
  }
  if (replaced)
    in.warning(string_tok.range,
               "a character beyond ASCII in a text is drawn as a space (POV-Ray's charset ascii)")
        .with_help("global_settings { charset utf8 } reads the string as UTF-8");
  if (undecoded)
    in.warning(string_tok.range, "a character of this string is beyond U+FFFF, which POV-Ray leaves out");
  if (codes.empty())
    in.warning(string_tok.range, "the string is empty: this text has no characters and draws nothing");
  if (thickness < 0)
    in.warning(
        thick_tok.range,
        fmt::format("the thickness of a text should be positive, not {}: as in POV-Ray it has faces at z = 0 "
                    "and z = {} but no sides, and nothing is inside it",
                    thickness, thickness));
  else if (thickness == 0)
    in.warning(thick_tok.range, "a text of thickness 0 is flat: nothing is inside it");
  if (offset.z != 0)
    in.warning(offset_tok.range,
               "the z of a text's offset is not used: POV-Ray moves the characters only in x and y");

  Layout layout = lay_out(*font, codes, offset, in.utf8_strings());
  std::string missing;
  for (uint32_t code : layout.missing)
    if (code != ' ') missing += (missing.empty() ? "" : ", ") + shown(code);
  if (!missing.empty())
    in.warning(string_tok.range,
               fmt::format("the font {} has no glyph for {}: POV-Ray draws its glyph 0 instead", font_name,
                           missing));
  // A glyph's crossing is reported as glyph * (segments + 2) + part, which must fit an int.
  size_t most = 0;
  for (const trace::PlacedGlyph& g : layout.glyphs) most = std::max(most, g.outline->segments.size());
  if (layout.glyphs.size() * (most + 2) > static_cast<size_t>(INT32_MAX)) {
    r.reject(string_tok.range,
             fmt::format("this string is too long for a text ({} characters)", codes.size()));
    return nullptr;
  }
  // Read back, the text is tilted again, and its matrix holds the first tilt: undone here.
  const std::string sdl = fmt::format(
      "text {{ {} {} {}, <{}, {}, {}> rotate <0, 0, -0.001> rotate <0, -0.001, 0> rotate <-0.001, 0, 0>",
      font_sdl, sdl_string(text), thickness, offset.x + 0.0, offset.y + 0.0, offset.z + 0.0);
  const std::string describe = fmt::format("text font {} string {} glyphs {} thickness {:g}", found->string(),
                                           sdl_string(text), layout.glyphs.size(), thickness);
  return trace::make_text(std::move(layout.glyphs), thickness, sdl, describe);
}

// POV-Ray turns every text by <0.001, 0.001, 0.001> degrees before its modifiers ("to fix cracks
// in text that lies along an axis"); the picture depends on it.
void tilt(ObjectValue& o) { o.transform = then(o.transform, rotation(Vec3(0.001))); }

}  // namespace

extern const ShapeSyntax kTextSyntax{grammar::kw("text"), kHelp, read_text, {}, nullptr, tilt};

}  // namespace povc::lower
