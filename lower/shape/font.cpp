// Fonts for the text object. FreeType reads the outlines (simple and composite glyphs) and the
// character maps: a well-kept font reader instead of one of our own. The few numbers POV-Ray 3.7
// takes from the font's tables directly, with its own reading of them, are read here from the
// raw tables FreeType hands over: the glyph headers' boxes (glyf), the metrics (hmtx) and the
// kerning pairs (kern).
#include "lower/shape/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>

namespace povc::lower {
namespace {

// Big-endian numbers in a raw table; past its end they read as 0 (a damaged font draws wrong,
// never out of bounds).
struct Bytes {
  std::vector<uint8_t> data;
  uint16_t u16(size_t at) const { return at + 2 <= data.size() ? uint16_t(data[at] << 8 | data[at + 1]) : 0; }
  int16_t s16(size_t at) const { return static_cast<int16_t>(u16(at)); }
  uint32_t u32(size_t at) const { return uint32_t(u16(at)) << 16 | u16(at + 2); }
};

Bytes raw_table(FT_Face face, FT_ULong tag) {
  Bytes b;
  FT_ULong length = 0;
  if (FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) != 0 || length == 0) return b;
  b.data.resize(length);
  if (FT_Load_Sfnt_Table(face, tag, 0, b.data.data(), &length) != 0) b.data.clear();
  return b;
}

struct KernPair {
  uint16_t left, right;
  int16_t value;
};
struct KernSubtable {
  uint16_t coverage = 0;
  std::vector<KernPair> pairs;
};

// POV-Ray's flags of a kern subtable's coverage and of a composite glyph's components.
constexpr uint16_t kKernHorizontal = 0x01, kKernMinimum = 0x02, kKernCrossStream = 0x04, kKernOverride = 0x08;
constexpr uint16_t kArgsAreWords = 0x0001, kArgsAreXy = 0x0002, kHaveScale = 0x0008, kMoreComponents = 0x0020,
                   kHaveXyScale = 0x0040, kHaveTwoByTwo = 0x0080, kUseMyMetrics = 0x0200;

struct Glyph {
  std::shared_ptr<const trace::GlyphOutline> outline;
  int x_min = 0;         // the header's, as POV-Ray keeps it (font units)
  uint32_t metrics = 0;  // whose advance and side bearing it takes
};

}  // namespace

class Font {
 public:
  ~Font() {
    if (face_) FT_Done_Face(face_);
    if (library_) FT_Done_FreeType(library_);
  }

  bool open(const std::filesystem::path& path, std::string& problem);
  uint32_t glyph_index(uint32_t code, bool unicode_first) const;
  Glyph glyph(uint32_t index, uint32_t code) const;
  int advance(uint32_t g) const { return g < advance_.size() ? advance_[g] : 0; }
  int lsb(uint32_t g) const { return g < lsb_.size() ? lsb_[g] : 0; }
  int kerning(uint32_t left, uint32_t right, int& y) const;
  int units_per_em() const { return units_per_em_; }

 private:
  Glyph load(uint32_t index, uint32_t code) const;
  uint32_t composite_metrics(uint32_t index, size_t at) const;

  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  int units_per_em_ = 1000;
  uint32_t glyph_count_ = 0;
  std::vector<uint16_t> advance_;
  std::vector<int16_t> lsb_;
  std::vector<uint32_t> loca_;
  Bytes glyf_;
  std::vector<KernSubtable> kern_;
  mutable std::mutex mutex_;  // FreeType's face is not to be used by two threads at once
  mutable std::map<std::pair<uint32_t, bool>, Glyph> glyphs_;
};

bool Font::open(const std::filesystem::path& path, std::string& problem) {
  if (FT_Init_FreeType(&library_) != 0) {
    problem = "FreeType could not start";
    return false;
  }
  if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
    problem = "it is not a font file FreeType can read";
    return false;
  }
  if (!FT_IS_SFNT(face_)) {
    problem = "it is not a TrueType font (.ttf or .ttc)";
    return false;
  }
  glyf_ = raw_table(face_, TTAG_glyf);
  const auto* head = static_cast<const TT_Header*>(FT_Get_Sfnt_Table(face_, FT_SFNT_HEAD));
  const auto* hhea = static_cast<const TT_HoriHeader*>(FT_Get_Sfnt_Table(face_, FT_SFNT_HHEA));
  if (glyf_.data.empty()) {
    problem = "its glyphs are not TrueType outlines (POV-Ray 3.7 reads only the glyf table, not CFF)";
    return false;
  }
  if (!head || !hhea || head->Units_Per_EM < 16 || head->Units_Per_EM > 16384) {
    problem = "its head or hhea table is missing or damaged";
    return false;
  }
  units_per_em_ = head->Units_Per_EM;
  glyph_count_ = static_cast<uint32_t>(face_->num_glyphs);
  const Bytes loca = raw_table(face_, TTAG_loca);
  for (uint32_t g = 0; g <= glyph_count_; ++g)
    loca_.push_back(head->Index_To_Loc_Format == 0 ? uint32_t(loca.u16(2 * g)) * 2 : loca.u32(4 * g));
  // hmtx: numberOfHMetrics pairs, then side bearings sharing the last advance.
  const Bytes hmtx = raw_table(face_, TTAG_hmtx);
  const uint32_t long_metrics = std::max<uint32_t>(1, hhea->number_Of_HMetrics);
  uint16_t last = 0;
  for (uint32_t g = 0; g < glyph_count_; ++g) {
    if (g < long_metrics) {
      last = hmtx.u16(4 * g);
      lsb_.push_back(hmtx.s16(4 * g + 2));
    } else {
      lsb_.push_back(hmtx.s16(4 * long_metrics + 2 * (g - long_metrics)));
    }
    advance_.push_back(last);
  }
  // kern: a 16-bit version and count (the old Windows form; Apple's 32-bit version reads as no
  // subtables, as in POV-Ray), then subtables of which only format 0 has pairs.
  const Bytes kern = raw_table(face_, TTAG_kern);
  if (!kern.data.empty()) {
    const uint16_t count = kern.u16(2);
    size_t at = 4;
    for (uint16_t k = 0; k < count && at < kern.data.size(); ++k) {
      KernSubtable t;
      const uint16_t length = kern.u16(at + 2);
      t.coverage = kern.u16(at + 4);
      if ((t.coverage >> 8) == 0) {
        const uint16_t pairs = kern.u16(at + 6);
        size_t p = at + 14;
        for (uint16_t i = 0; i < pairs; ++i, p += 6)
          t.pairs.push_back({kern.u16(p), kern.u16(p + 2), kern.s16(p + 4)});
        at = p;
      } else {
        at += std::max<size_t>(length, 6);
      }
      kern_.push_back(std::move(t));
    }
  }
  return true;
}

// POV-Ray's search for the character: under charset ascii the Macintosh map first, then the
// Windows and Unicode ones (under utf8 the Unicode one first); the first map of a platform that
// it reads (format 0, 4 or 6) answers, even with glyph 0. A format 4 map is asked again at
// U+F000 + code for the codes below 256, where symbol fonts keep their glyphs.
uint32_t Font::glyph_index(uint32_t code, bool unicode_first) const {
  std::lock_guard<std::mutex> lock(mutex_);
  constexpr int kAsciiOrder[] = {1, 3, 0, 3}, kUnicodeOrder[] = {0, 3, 1, 3};
  for (const int platform : unicode_first ? kUnicodeOrder : kAsciiOrder) {
    for (int k = 0; k < face_->num_charmaps; ++k) {
      FT_CharMap map = face_->charmaps[k];
      if (map->platform_id != platform) continue;
      const long format = FT_Get_CMap_Format(map);
      if (format != 0 && format != 4 && format != 6) continue;
      FT_Set_Charmap(face_, map);
      if (format == 0 && code > 255) return 0;
      uint32_t g = FT_Get_Char_Index(face_, code);
      if (g == 0 && format == 4 && code < 0x100) g = FT_Get_Char_Index(face_, code + 0xF000);
      return g;
    }
  }
  return 0;
}

Glyph Font::glyph(uint32_t index, uint32_t code) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::pair<uint32_t, bool> key{index, code == ' '};
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  return glyphs_[key] = load(index, code);
}

// A composite glyph's component with USE_MY_METRICS lends it its metrics (POV-Ray reads only
// the components placed by x, y offsets).
uint32_t Font::composite_metrics(uint32_t index, size_t at) const {
  uint32_t metrics = index;
  for (int guard = 0; guard < 256 && at + 4 <= glyf_.data.size(); ++guard) {
    const uint16_t flags = glyf_.u16(at), component = glyf_.u16(at + 2);
    at += 4 + ((flags & kArgsAreWords) ? 4 : 2);
    at += (flags & kHaveScale) ? 2 : (flags & kHaveXyScale) ? 4 : (flags & kHaveTwoByTwo) ? 8 : 0;
    if ((flags & kArgsAreXy) && (flags & kUseMyMetrics)) metrics = component;
    if (!(flags & kMoreComponents)) break;
  }
  return metrics;
}

Glyph Font::load(uint32_t index, uint32_t code) const {
  Glyph glyph;
  glyph.metrics = index;
  auto outline = std::make_shared<trace::GlyphOutline>();
  glyph.outline = outline;
  // POV-Ray draws nothing for a space and gives it an empty box.
  if (code == ' ' || index >= glyph_count_) return glyph;
  // POV-Ray reads the glyph's header where loca says its data begins; an empty glyph has none
  // there, and what it reads is the next glyph's (so it draws that one).
  const size_t at = loca_[index];
  if (at + 10 > glyf_.data.size()) return glyph;
  uint32_t source = index;
  while (source + 1 < glyph_count_ && loca_[source + 1] <= at) ++source;
  const int contours = glyf_.s16(at);
  int x_min = glyf_.s16(at + 2), y_min = glyf_.s16(at + 4), x_max = glyf_.s16(at + 6),
      y_max = glyf_.s16(at + 8);
  if (contours < 0) glyph.metrics = composite_metrics(index, at + 10);
  if (contours != 0 &&
      FT_Load_Glyph(face_, source, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0 &&
      face_->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
    const FT_Outline& o = face_->glyph->outline;
    const double em = units_per_em_;
    int first = 0;
    std::vector<double> xs, ys;
    std::vector<bool> on;
    for (int c = 0; c < o.n_contours; ++c) {
      xs.clear(), ys.clear(), on.clear();
      for (int p = first; p <= o.contours[c] && p < o.n_points; ++p) {
        const long x = o.points[p].x, y = o.points[p].y;
        if (contours > 0) {
          // POV-Ray widens the header's box to the points.
          x_min = std::min<int>(x_min, x), x_max = std::max<int>(x_max, x);
          y_min = std::min<int>(y_min, y), y_max = std::max<int>(y_max, y);
        } else {
          // For a composite it compares points in em units with the box in font units and
          // truncates what it takes: reproduced, since the first glyph's place depends on it.
          const double ex = x / em, ey = y / em;
          if (ex < x_min) x_min = static_cast<int16_t>(ex);
          if (ex > x_max) x_max = static_cast<int16_t>(ex);
          if (ey < y_min) y_min = static_cast<int16_t>(ey);
          if (ey > y_max) y_max = static_cast<int16_t>(ey);
        }
        xs.push_back(static_cast<double>(x) / em);
        ys.push_back(static_cast<double>(y) / em);
        on.push_back(FT_CURVE_TAG(o.tags[p]) == FT_CURVE_TAG_ON);
      }
      first = o.contours[c] + 1;
      trace::add_contour(xs, ys, on, outline->segments);
    }
  }
  glyph.x_min = x_min;
  outline->x_min = x_min / static_cast<double>(units_per_em_);
  outline->y_min = y_min / static_cast<double>(units_per_em_);
  outline->x_max = x_max / static_cast<double>(units_per_em_);
  outline->y_max = y_max / static_cast<double>(units_per_em_);
  return glyph;
}

// POV-Ray's kerning between glyph `left` (the previous character's glyph) and the metrics glyph
// `right`: every horizontal subtable (judged by the first subtable's coverage, as POV-Ray
// does) adds or sets its pair's value; never more than one em to the left.
int Font::kerning(uint32_t left, uint32_t right, int& y) const {
  int x = 0, min_x = -units_per_em_, min_y = -units_per_em_;
  y = 0;
  if (kern_.empty()) return 0;
  const uint16_t coverage = kern_[0].coverage;
  for (const KernSubtable& t : kern_) {
    if (!(coverage & kKernHorizontal)) continue;
    for (const KernPair& p : t.pairs) {
      if (p.left == left && p.right == right) {
        if (coverage & kKernMinimum) {
          (coverage & kKernCrossStream ? min_y : min_x) = p.value;
        } else if (coverage & kKernCrossStream) {
          y = p.value == INT16_MIN ? 0 : (coverage & kKernOverride) ? p.value : y + p.value;
        } else {
          x = (coverage & kKernOverride) ? p.value : x + p.value;
        }
        break;
      }
      if (p.left > left) break;
    }
  }
  y = std::max(y, min_y);
  return std::max(x, min_x);
}

std::shared_ptr<const Font> load_font(const std::filesystem::path& path, std::string& problem) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const Font>> fonts;
  const std::string key = path.lexically_normal().string();
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = fonts.find(key); it != fonts.end()) return it->second;
  auto font = std::make_shared<Font>();
  if (!font->open(path, problem)) return nullptr;
  fonts[key] = font;
  return font;
}

Layout lay_out(const Font& font, const std::vector<uint32_t>& codes, const ir::Vec3& offset,
               bool unicode_first) {
  Layout out;
  const double funit = 1.0 / font.units_per_em();
  double total_x = 0, total_y = 0;
  uint32_t last_index = 0;
  for (size_t i = 0; i < codes.size(); ++i) {
    const uint32_t index = font.glyph_index(codes[i], unicode_first);
    if (index == 0 && std::find(out.missing.begin(), out.missing.end(), codes[i]) == out.missing.end())
      out.missing.push_back(codes[i]);
    const Glyph g = font.glyph(index, codes[i]);
    const int aw = font.advance(g.metrics), lsb = font.lsb(g.metrics);
    trace::PlacedGlyph placed{g.outline, 0, 0};
    if (i == 0) {
      // The first glyph's left edge at the origin.
      placed.x = -g.x_min * funit;
      total_x = (aw - lsb) * funit;
    } else {
      int kern_y = 0;
      const int kern_x = font.kerning(last_index, g.metrics, kern_y);
      placed.x = total_x + (lsb - g.x_min + kern_x) * funit;
      placed.y = total_y + kern_y * funit;
      total_x += (aw + kern_x) * funit;
    }
    total_x += offset.x;
    total_y += offset.y;
    out.glyphs.push_back(std::move(placed));
    last_index = index;
  }
  return out;
}

}  // namespace povc::lower
