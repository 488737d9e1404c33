// TrueType fonts for the text object, read with FreeType (outlines, character maps) and laid out
// as POV-Ray 3.7 lays out a string: its advance widths and left side bearings (hmtx), its kerning
// (the kern table's format 0 pairs, read as POV-Ray reads them) and its glyph boxes (the glyf
// headers).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "trace/ir.h"
#include "trace/shape/text.h"

namespace povc::lower {

class Font;

// The font in `path` (the first font of a collection), shared by every text that uses it;
// nothing, with `problem` set, when it is not a TrueType font povc can read.
std::shared_ptr<const Font> load_font(const std::filesystem::path& path, std::string& problem);

struct Layout {
  std::vector<trace::PlacedGlyph> glyphs;
  std::vector<uint32_t> missing;  // codes the font has no glyph for (drawn as its glyph 0)
};

// POV-Ray's layout of the codes (looked up in the character maps in the order POV-Ray takes
// them under `charset ascii`, or under `utf8` when `unicode_first`): the first
// glyph's left edge at x = 0, each next one at the previous advance plus its kerning, and `offset` (x and y;
// POV-Ray drops z) added after each.
Layout lay_out(const Font& font, const std::vector<uint32_t>& codes, const ir::Vec3& offset,
               bool unicode_first);

}  // namespace povc::lower
