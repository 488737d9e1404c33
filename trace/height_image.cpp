// Small readers for the image formats a height_field takes: PNG (libpng), PGM and PPM (plain and
// raw), TGA (uncompressed and run-length, palette, grey and colour). Each turns its pixels into
// POV-Ray's 16-bit heights as it reads them.
#include "trace/height_image.h"

#include <png.h>

#include <cctype>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <vector>

namespace povc::trace {
namespace {

// Larger images are refused rather than allocated (a smooth field keeps 8 bytes a pixel).
constexpr long kMaxSide = 1 << 15;
constexpr long kMaxPixels = 1L << 26;

// POV-Ray's conversions, in its single precision.
uint16_t from_grey(float grey) { return static_cast<uint16_t>(grey * 65535.0f); }
uint16_t from_index(unsigned index) { return static_cast<uint16_t>(index * 256); }
// An 8-bit grey PNG: POV-Ray reads it as a grey palette put into an 8-bit grey image, so each
// level goes through its colour-to-grey sum (0.297, 0.589, 0.114 in single precision) and back
// to 8 bits by truncation; 85 of the 256 levels come out one lower. Measured against POV-Ray
// 3.7.0.10 for every level (white stays 255).
uint16_t from_grey_png8(unsigned v) {
  if (v >= 255) return 65535;
  const float g = static_cast<float>(v) / 255.0f;
  const float grey = g * 0.297f + g * 0.589f + g * 0.114f;
  const auto stored = static_cast<unsigned>(grey * 255.0f);
  return from_grey(static_cast<float>(stored) / 255.0f);
}
uint16_t from_rgb8(unsigned r, unsigned g) {
  // Red the high byte, green the low one: (r * 256 + g) * 255 with r and g in [0, 1]
  // (POV-Ray 3.7.0.10 gives 2760 for red 10, green 200).
  const float rf = static_cast<float>(r) / 255.0f, gf = static_cast<float>(g) / 255.0f;
  return static_cast<uint16_t>((rf * 256.0 + gf) * 255.0);
}
uint16_t from_rgb16(unsigned r, unsigned g, unsigned b) {
  const float rf = static_cast<float>(r) / 65535.0f, gf = static_cast<float>(g) / 65535.0f,
              bf = static_cast<float>(b) / 65535.0f;
  return from_grey(rf * 0.297f + gf * 0.589f + bf * 0.114f);
}

bool check_size(long w, long h, HeightGrid& grid, std::string& problem) {
  if (w < 2 || h < 2) {
    problem = "a height field needs an image of at least 2 x 2 pixels";
    return false;
  }
  if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels) {
    problem = "the image is larger than povc takes for a height field (8192 x 8192 pixels)";
    return false;
  }
  grid.width = static_cast<int>(w);
  grid.depth = static_cast<int>(h);
  grid.heights.assign(static_cast<size_t>(w) * h, 0);
  return true;
}

// ---- PNG -----------------------------------------------------------------------------------

struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::FILE* file = nullptr;
  std::string message;
  ~PngReader() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
  static void on_error(png_structp p, png_const_charp m) {
    static_cast<PngReader*>(png_get_error_ptr(p))->message = m;
    png_longjmp(p, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}
};

bool read_png(const std::string& path, HeightGrid& grid, std::string& problem) {
  PngReader r;
  r.file = std::fopen(path.c_str(), "rb");
  if (!r.file) {
    problem = "cannot open it";
    return false;
  }
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, r.file) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    problem = "it is not a PNG file";
    return false;
  }
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r, PngReader::on_error, PngReader::on_warning);
  if (!r.png) {
    problem = "cannot initialise libpng";
    return false;
  }
  r.info = png_create_info_struct(r.png);
  std::vector<png_bytep> rows;
  std::vector<unsigned char> data;
  if (setjmp(png_jmpbuf(r.png))) {
    problem = "a bad PNG file: " + r.message;
    return false;
  }
  png_init_io(r.png, r.file);
  png_set_sig_bytes(r.png, 8);
  png_read_info(r.png, r.info);
  const png_uint_32 w = png_get_image_width(r.png, r.info), h = png_get_image_height(r.png, r.info);
  const int type = png_get_color_type(r.png, r.info);
  const int depth = png_get_bit_depth(r.png, r.info);
  if (!check_size(w, h, grid, problem)) return false;
  // Indices and grey levels of fewer than 8 bits: one byte each (grey scaled up to 8 bits).
  if (depth < 8) {
    if (type == PNG_COLOR_TYPE_GRAY)
      png_set_expand_gray_1_2_4_to_8(r.png);
    else
      png_set_packing(r.png);
  }
  png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  const size_t stride = png_get_rowbytes(r.png, r.info);
  data.resize(stride * h);
  rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = data.data() + y * stride;
  png_read_image(r.png, rows.data());
  const int channels = png_get_channels(r.png, r.info);
  for (png_uint_32 y = 0; y < h; ++y)
    for (png_uint_32 x = 0; x < w; ++x) {
      uint16_t& out = grid.heights[static_cast<size_t>(y) * w + x];
      if (depth == 16) {
        // Samples are big-endian in the file.
        const unsigned char* s = rows[y] + static_cast<size_t>(x) * channels * 2;
        auto at = [&](int c) { return static_cast<unsigned>((s[2 * c] << 8) | s[2 * c + 1]); };
        if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA)
          out = from_grey(static_cast<float>(at(0)) / 65535.0f);
        else
          out = from_rgb16(at(0), at(1), at(2));
      } else {
        const unsigned char* s = rows[y] + static_cast<size_t>(x) * channels;
        if (type == PNG_COLOR_TYPE_PALETTE)
          out = from_index(s[0]);
        else if (type == PNG_COLOR_TYPE_GRAY)
          out = from_grey_png8(s[0]);
        else if (type == PNG_COLOR_TYPE_GRAY_ALPHA)
          out = from_grey(static_cast<float>(s[0]) / 255.0f);
        else
          out = from_rgb8(s[0], s[1]);
      }
    }
  return true;
}

// ---- PGM and PPM ---------------------------------------------------------------------------

struct Bytes {
  std::vector<unsigned char> data;
  size_t pos = 0;
  bool end() const { return pos >= data.size(); }
  // The next header number, after blanks and # comments; -1 if there is none.
  long number() {
    for (;;) {
      while (!end() && std::isspace(data[pos])) ++pos;
      if (!end() && data[pos] == '#') {
        while (!end() && data[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    if (end() || !std::isdigit(data[pos])) return -1;
    long v = 0;
    while (!end() && std::isdigit(data[pos]) && v < (1L << 30)) v = v * 10 + (data[pos++] - '0');
    return v;
  }
};

bool read_file_bytes(const std::string& path, Bytes& b, std::string& problem) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem = "cannot open it";
    return false;
  }
  b.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

bool read_pnm(const std::string& path, bool colour, HeightGrid& grid, std::string& problem) {
  Bytes b;
  if (!read_file_bytes(path, b, problem)) return false;
  if (b.data.size() < 2 || b.data[0] != 'P') {
    problem = colour ? "it is not a PPM file" : "it is not a PGM file";
    return false;
  }
  const char kind = static_cast<char>(b.data[1]);
  const bool raw = kind == (colour ? '6' : '5');
  if (!raw && kind != (colour ? '3' : '2')) {
    problem = colour ? "it is not a PPM file (P3 or P6)" : "it is not a PGM file (P2 or P5)";
    return false;
  }
  b.pos = 2;
  const long w = b.number(), h = b.number(), maxval = b.number();
  if (w < 0 || h < 0 || maxval <= 0 || maxval > 65535) {
    problem = "its header is bad";
    return false;
  }
  if (!check_size(w, h, grid, problem)) return false;
  if (raw) ++b.pos;  // the one blank after the header
  const bool wide = maxval > 255;
  auto sample = [&](long& v) {
    if (!raw) return (v = b.number()) >= 0;
    const size_t need = wide ? 2 : 1;
    if (b.pos + need > b.data.size()) return false;
    v = wide ? (b.data[b.pos] << 8) | b.data[b.pos + 1] : b.data[b.pos];
    b.pos += need;
    return true;
  };
  for (size_t k = 0; k < grid.heights.size(); ++k) {
    long c[3] = {0, 0, 0};
    for (int i = 0; i < (colour ? 3 : 1); ++i)
      if (!sample(c[i])) {
        problem = "it ends before its last pixel";
        return false;
      }
    const float m = static_cast<float>(maxval);
    if (!colour)
      grid.heights[k] = from_grey(static_cast<float>(c[0]) / m);
    else if (wide)
      grid.heights[k] = from_rgb16(c[0] * 65535 / maxval, c[1] * 65535 / maxval, c[2] * 65535 / maxval);
    else
      grid.heights[k] = from_rgb8(c[0] * 255 / maxval, c[1] * 255 / maxval);
  }
  return true;
}

// ---- TGA -----------------------------------------------------------------------------------

bool read_tga(const std::string& path, HeightGrid& grid, std::string& problem) {
  Bytes b;
  if (!read_file_bytes(path, b, problem)) return false;
  const auto& d = b.data;
  if (d.size() < 18) {
    problem = "it is not a TGA file";
    return false;
  }
  const int id_len = d[0], map_type = d[1], type = d[2];
  const int map_first = d[3] | (d[4] << 8), map_len = d[5] | (d[6] << 8), map_bits = d[7];
  const long w = d[12] | (d[13] << 8), h = d[14] | (d[15] << 8);
  const int bits = d[16], descriptor = d[17];
  const int base = type & 7;
  const bool rle = (type & 8) != 0;
  if ((base != 1 && base != 2 && base != 3) || (base == 1 && (map_type != 1 || bits != 8)) ||
      (base == 2 && bits != 16 && bits != 24 && bits != 32) || (base == 3 && bits != 8)) {
    problem = "it is a TGA file of a kind povc does not read (palette, grey or colour only)";
    return false;
  }
  if (!check_size(w, h, grid, problem)) return false;
  size_t pos = 18 + id_len + (map_type == 1 ? static_cast<size_t>(map_len) * ((map_bits + 7) / 8) : 0);
  const int bytes = bits / 8;
  std::vector<unsigned char> pixels(static_cast<size_t>(w) * h * bytes);
  for (size_t k = 0; k < pixels.size();) {
    if (!rle) {
      if (pos >= d.size()) break;
      pixels[k++] = d[pos++];
      continue;
    }
    if (pos >= d.size()) break;
    const int head = d[pos++], count = (head & 0x7f) + 1;
    for (int i = 0; i < count && k < pixels.size(); ++i) {
      const size_t from = head & 0x80 ? pos : pos + static_cast<size_t>(i) * bytes;
      if (from + bytes > d.size()) break;
      for (int j = 0; j < bytes; ++j) pixels[k++] = d[from + j];
    }
    pos += head & 0x80 ? bytes : static_cast<size_t>(count) * bytes;
  }
  const bool top_first = (descriptor & 0x20) != 0;
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x) {
      const long row = top_first ? y : h - 1 - y;
      const unsigned char* p = &pixels[(static_cast<size_t>(row) * w + x) * bytes];
      uint16_t& out = grid.heights[static_cast<size_t>(y) * w + x];
      if (base == 1)
        out = from_index(p[0] >= map_first ? p[0] - map_first : p[0]);
      else if (base == 3)
        out = from_grey(static_cast<float>(p[0]) / 255.0f);
      else if (bits == 16)
        out = from_rgb8(((p[1] >> 2) & 31) * 255 / 31, (((p[1] & 3) << 3) | (p[0] >> 5)) * 255 / 31);
      else
        out = from_rgb8(p[2], p[1]);  // stored blue, green, red
    }
  return true;
}

}  // namespace

bool read_height_image(const std::string& path, HeightImageKind kind, HeightGrid& grid,
                       std::string& problem) {
  switch (kind) {
    case HeightImageKind::Png: return read_png(path, grid, problem);
    case HeightImageKind::Pgm: return read_pnm(path, false, grid, problem);
    case HeightImageKind::Ppm: return read_pnm(path, true, grid, problem);
    case HeightImageKind::Tga: return read_tga(path, grid, problem);
  }
  return false;
}

}  // namespace povc::trace
