// Small readers for the image formats a scene may name: PNG (libpng), JPEG (libjpeg), PGM and
// PPM (plain and raw), TGA (uncompressed and run-length, palette, grey and colour). Each keeps
// the samples as the file stores them.
#include "trace/image_read.h"

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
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

// Larger images are refused rather than allocated.
constexpr long kMaxSide = 1 << 15;
constexpr long kMaxPixels = 1L << 26;

bool check_size(long w, long h, DecodedImage& image, std::string& problem) {
  if (w < 1 || h < 1) {
    problem = "the image has no pixels";
    return false;
  }
  if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels) {
    problem = "the image is larger than povc reads (32768 pixels a side, 8192 x 8192 in all)";
    return false;
  }
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.samples.assign(static_cast<size_t>(w) * h * image.channels(), 0);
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

bool read_png(const std::string& path, DecodedImage& image, std::string& problem) {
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
  image.source = DecodedImage::Source::Png;
  image.layout = type == PNG_COLOR_TYPE_PALETTE             ? DecodedImage::Layout::Palette
                 : (type & PNG_COLOR_MASK_COLOR) == 0 ? DecodedImage::Layout::Grey
                                                          : DecodedImage::Layout::Colour;
  image.alpha = (type & PNG_COLOR_MASK_ALPHA) != 0;
  image.max_value = depth == 16 ? 65535 : 255;
  image.grey_png8 = type == PNG_COLOR_TYPE_GRAY && depth <= 8;
  if (png_get_valid(r.png, r.info, PNG_INFO_sRGB)) {
    image.file_gamma = DecodedImage::FileGamma::Srgb;
  } else if (png_get_valid(r.png, r.info, PNG_INFO_gAMA)) {
    double g = 1 / 2.2;
    png_get_gAMA(r.png, r.info, &g);
    if (g > 0) {
      image.file_gamma = DecodedImage::FileGamma::Power;
      image.encoding_gamma = g;
    }
  }
  if (!check_size(w, h, image, problem)) return false;
  if (image.layout == DecodedImage::Layout::Palette) {
    png_colorp palette = nullptr;
    int count = 0;
    png_get_PLTE(r.png, r.info, &palette, &count);
    png_bytep trans = nullptr;
    int num_trans = 0;
    if (png_get_valid(r.png, r.info, PNG_INFO_tRNS)) png_get_tRNS(r.png, r.info, &trans, &num_trans, nullptr);
    for (int k = 0; k < count; ++k)
      image.palette.push_back({palette[k].red, palette[k].green, palette[k].blue,
                               static_cast<uint8_t>(k < num_trans ? trans[k] : 255)});
  }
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
  const int channels = image.channels();
  uint16_t* out = image.samples.data();
  for (png_uint_32 y = 0; y < h; ++y) {
    const unsigned char* s = rows[y];
    for (png_uint_32 k = 0; k < w * static_cast<png_uint_32>(channels); ++k) {
      // Samples are big-endian in the file.
      *out++ = depth == 16 ? static_cast<uint16_t>((s[2 * k] << 8) | s[2 * k + 1]) : s[k];
    }
  }
  return true;
}

// ---- JPEG ----------------------------------------------------------------------------------

// libjpeg reports a fatal error through error_exit, which must not return: it jumps back to
// the reader with the message kept.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
  static void on_error(j_common_ptr info) {
    auto* self = reinterpret_cast<JpegError*>(info->err);
    info->err->format_message(info, self->message);
    std::longjmp(self->jump, 1);
  }
};

struct JpegReader {
  jpeg_decompress_struct info{};
  JpegError error;
  std::FILE* file = nullptr;
  bool created = false;
  ~JpegReader() {
    if (created) jpeg_destroy_decompress(&info);
    if (file) std::fclose(file);
  }
};

bool read_jpeg(const std::string& path, DecodedImage& image, std::string& problem) {
  JpegReader r;
  r.file = std::fopen(path.c_str(), "rb");
  if (!r.file) {
    problem = "cannot open it";
    return false;
  }
  r.info.err = jpeg_std_error(&r.error.mgr);
  r.error.mgr.error_exit = JpegError::on_error;
  r.error.mgr.output_message = [](j_common_ptr) {};  // warnings are not shown
  std::vector<unsigned char> row;
  if (setjmp(r.error.jump)) {
    problem = std::string("a bad JPEG file: ") + r.error.message;
    return false;
  }
  jpeg_create_decompress(&r.info);
  r.created = true;
  jpeg_stdio_src(&r.info, r.file);
  jpeg_read_header(&r.info, TRUE);
  // Grey stays grey; every other colour space comes out as RGB.
  const bool grey = r.info.jpeg_color_space == JCS_GRAYSCALE;
  r.info.out_color_space = grey ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&r.info);
  image.source = DecodedImage::Source::Jpeg;
  image.layout = grey ? DecodedImage::Layout::Grey : DecodedImage::Layout::Colour;
  image.alpha = false;
  image.max_value = 255;
  if (!check_size(r.info.output_width, r.info.output_height, image, problem)) {
    jpeg_abort_decompress(&r.info);
    return false;
  }
  const size_t stride = static_cast<size_t>(r.info.output_width) * r.info.output_components;
  row.resize(stride);
  uint16_t* out = image.samples.data();
  const size_t per_row = static_cast<size_t>(image.width) * image.channels();
  while (r.info.output_scanline < r.info.output_height) {
    JSAMPROW rows[1] = {row.data()};
    jpeg_read_scanlines(&r.info, rows, 1);
    for (size_t k = 0; k < per_row; ++k) *out++ = row[k];
  }
  jpeg_finish_decompress(&r.info);
  return true;
}

// ---- GIF -----------------------------------------------------------------------------------

// The first image of a GIF file (87a or 89a): its palette (the local one, else the global one),
// its LZW-coded indices, and a graphic control block's transparent index as an entry of alpha 0.
bool read_gif(const std::vector<unsigned char>& d, DecodedImage& image, std::string& problem) {
  auto bad = [&](const char* why) {
    problem = std::string("a bad GIF file: ") + why;
    return false;
  };
  if (d.size() < 13 || d[0] != 'G' || d[1] != 'I' || d[2] != 'F') {
    problem = "it is not a GIF file";
    return false;
  }
  size_t pos = 13;
  auto read_table = [&](int flags, std::vector<std::array<uint8_t, 4>>& table) {
    if (!(flags & 0x80)) return true;
    const size_t n = size_t{2} << (flags & 7);
    if (pos + 3 * n > d.size()) return false;
    table.clear();
    for (size_t k = 0; k < n; ++k, pos += 3) table.push_back({d[pos], d[pos + 1], d[pos + 2], 255});
    return true;
  };
  std::vector<std::array<uint8_t, 4>> global, local;
  if (!read_table(d[10], global)) return bad("its colour table is cut short");
  int transparent = -1;
  for (;;) {
    if (pos >= d.size()) return bad("it holds no image");
    const int kind = d[pos++];
    if (kind == 0x21) {  // an extension: its label, then sub-blocks
      if (pos >= d.size()) return bad("it ends in an extension");
      const int label = d[pos++];
      if (label == 0xF9 && pos + 5 <= d.size() && d[pos] >= 4 && (d[pos + 1] & 1)) transparent = d[pos + 4];
      while (pos < d.size() && d[pos] != 0) pos += d[pos] + 1;
      ++pos;
      continue;
    }
    if (kind != 0x2C) return bad(kind == 0x3B ? "it holds no image" : "an unknown block");
    break;
  }
  if (pos + 9 > d.size()) return bad("its image descriptor is cut short");
  const long w = d[pos + 4] | (d[pos + 5] << 8), h = d[pos + 6] | (d[pos + 7] << 8);
  const int flags = d[pos + 8];
  pos += 9;
  local = global;
  if (!read_table(flags, local)) return bad("its colour table is cut short");
  if (local.empty()) return bad("it has no colour table");
  if (transparent >= 0 && transparent < static_cast<int>(local.size())) local[transparent][3] = 0;
  image.source = DecodedImage::Source::Gif;
  image.layout = DecodedImage::Layout::Palette;
  image.alpha = false;
  image.max_value = 255;
  image.palette = local;
  if (!check_size(w, h, image, problem)) return false;
  if (pos >= d.size()) return bad("it ends before its pixels");
  const int min_size = d[pos++];
  if (min_size < 2 || min_size > 11) return bad("its code size is out of range");
  // The sub-blocks' bytes, joined.
  std::vector<unsigned char> codes;
  while (pos < d.size() && d[pos] != 0) {
    const size_t n = d[pos++];
    if (pos + n > d.size()) break;
    codes.insert(codes.end(), d.begin() + static_cast<long>(pos), d.begin() + static_cast<long>(pos + n));
    pos += n;
  }
  // LZW: each code is a prefix code and a last byte; the first byte of a string is kept too.
  const int clear = 1 << min_size, stop = clear + 1;
  std::vector<uint16_t> prefix(4096);
  std::vector<uint8_t> suffix(4096), first(4096);
  for (int k = 0; k < clear; ++k) suffix[k] = first[k] = static_cast<uint8_t>(k);
  int size = min_size + 1, next = clear + 2, previous = -1;
  size_t bit = 0, out = 0;
  const size_t total = image.samples.size();
  std::vector<uint8_t> stack;
  std::vector<uint8_t> indices(total, 0);
  while (out < total && bit + size <= codes.size() * 8) {
    int code = 0;
    for (int k = 0; k < size; ++k, ++bit) code |= ((codes[bit >> 3] >> (bit & 7)) & 1) << k;
    if (code == clear) {
      size = min_size + 1;
      next = clear + 2;
      previous = -1;
      continue;
    }
    if (code == stop) break;
    int c = code;
    stack.clear();
    if (code >= next) {  // the string being defined: the previous one and its own first byte
      if (previous < 0 || code > next) return bad("a code out of sequence");
      stack.push_back(first[previous]);
      c = previous;
    }
    while (c >= clear) {
      stack.push_back(suffix[c]);
      c = prefix[c];
    }
    stack.push_back(static_cast<uint8_t>(c));
    for (auto it = stack.rbegin(); it != stack.rend() && out < total; ++it) indices[out++] = *it;
    if (previous >= 0 && next < 4096) {
      prefix[next] = static_cast<uint16_t>(previous);
      suffix[next] = stack.back();
      first[next] = first[previous];
      ++next;
      if (next == (1 << size) && size < 12) ++size;
    }
    previous = code;
  }
  if (out < total) return bad("it ends before its last pixel");
  // POV-Ray 3.7.0.10 keeps an interlaced image's rows in the order the file holds them (its four
  // passes one after another), as measured; so does povc, for the same picture.
  std::copy(indices.begin(), indices.end(), image.samples.begin());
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

bool read_pnm(const std::string& path, bool colour, DecodedImage& image, std::string& problem) {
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
  image.source = DecodedImage::Source::Pnm;
  image.layout = colour ? DecodedImage::Layout::Colour : DecodedImage::Layout::Grey;
  image.alpha = false;
  image.max_value = static_cast<unsigned>(maxval);
  if (!check_size(w, h, image, problem)) return false;
  if (raw) ++b.pos;  // the one blank after the header
  const bool wide = maxval > 255;
  for (uint16_t& s : image.samples) {
    long v = 0;
    if (!raw) {
      v = b.number();
    } else if (b.pos + (wide ? 2 : 1) <= b.data.size()) {
      v = wide ? (b.data[b.pos] << 8) | b.data[b.pos + 1] : b.data[b.pos];
      b.pos += wide ? 2 : 1;
    } else {
      v = -1;
    }
    if (v < 0) {
      problem = "it ends before its last pixel";
      return false;
    }
    s = static_cast<uint16_t>(std::min(v, maxval));
  }
  return true;
}

// ---- TGA -----------------------------------------------------------------------------------

bool read_tga(const std::string& path, DecodedImage& image, std::string& problem) {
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
  image.source = DecodedImage::Source::Tga;
  image.layout = base == 1   ? DecodedImage::Layout::Palette
                 : base == 3 ? DecodedImage::Layout::Grey
                             : DecodedImage::Layout::Colour;
  image.alpha = base == 2 && bits == 32;
  image.max_value = 255;
  if (!check_size(w, h, image, problem)) return false;
  size_t pos = 18 + id_len;
  if (map_type == 1) {
    const int entry = (map_bits + 7) / 8;
    for (int k = 0; k < map_len && base == 1; ++k) {
      const size_t at = pos + static_cast<size_t>(k) * entry;
      std::array<uint8_t, 4> c{0, 0, 0, 255};
      if (at + entry <= d.size()) {
        if (entry >= 3) {
          c = {d[at + 2], d[at + 1], d[at], static_cast<uint8_t>(entry == 4 ? d[at + 3] : 255)};
        } else if (entry == 2) {
          const unsigned v = d[at] | (d[at + 1] << 8);
          c = {static_cast<uint8_t>(((v >> 10) & 31) * 255 / 31), static_cast<uint8_t>(((v >> 5) & 31) * 255 / 31),
               static_cast<uint8_t>((v & 31) * 255 / 31), 255};
        }
      }
      image.palette.push_back(c);
    }
    pos += static_cast<size_t>(map_len) * entry;
  }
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
  const int channels = image.channels();
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x) {
      const long row = top_first ? y : h - 1 - y;
      const unsigned char* p = &pixels[(static_cast<size_t>(row) * w + x) * bytes];
      uint16_t* out = image.samples.data() + (static_cast<size_t>(y) * w + x) * channels;
      if (base == 1) {
        out[0] = static_cast<uint16_t>(p[0] >= map_first ? p[0] - map_first : p[0]);
      } else if (base == 3) {
        out[0] = p[0];
      } else if (bits == 16) {
        // 5 bits each of red, green and blue, scaled up to 8 bits.
        out[0] = static_cast<uint16_t>(((p[1] >> 2) & 31) * 255 / 31);
        out[1] = static_cast<uint16_t>((((p[1] & 3) << 3) | (p[0] >> 5)) * 255 / 31);
        out[2] = static_cast<uint16_t>((p[0] & 31) * 255 / 31);
      } else {
        out[0] = p[2];  // stored blue, green, red (, alpha)
        out[1] = p[1];
        out[2] = p[0];
        if (bits == 32) out[3] = p[3];
      }
    }
  return true;
}

}  // namespace

bool read_image_file(const std::string& path, ImageFileKind kind, DecodedImage& image, std::string& problem) {
  image = DecodedImage{};
  switch (kind) {
    case ImageFileKind::Png: return read_png(path, image, problem);
    case ImageFileKind::Jpeg: return read_jpeg(path, image, problem);
    case ImageFileKind::Pgm: return read_pnm(path, false, image, problem);
    case ImageFileKind::Ppm: return read_pnm(path, true, image, problem);
    case ImageFileKind::Tga: return read_tga(path, image, problem);
    case ImageFileKind::Gif: {
      Bytes b;
      return read_file_bytes(path, b, problem) && read_gif(b.data, image, problem);
    }
  }
  return false;
}

}  // namespace povc::trace
