// The one reader of image files that scenes name (height_field, image_map, image_pattern,
// bump_map): PNG (libpng), JPEG (libjpeg), GIF (its LZW decoded here), PGM and PPM (plain and raw), TGA (uncompressed and
// run-length, palette, grey and colour). It gives the samples as the file holds them; what a
// height or a colour is made of them is for its user (trace/height_image.h, trace/image_map.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace povc::trace {

enum class ImageFileKind { Png, Pgm, Ppm, Tga, Jpeg, Gif };

struct DecodedImage {
  enum class Layout : uint8_t { Palette, Grey, Colour };
  // Where the pixels came from, where POV-Ray treats them differently: an 8-bit (or fewer bits)
  // grey PNG is a grey palette to POV-Ray (trace/height_image.cpp, trace/image_map.cpp).
  enum class Source : uint8_t { Png, Pnm, Tga, Jpeg, Gif };
  // The file's word on its encoding: none, an sRGB chunk, or a gAMA chunk's encoding gamma.
  enum class FileGamma : uint8_t { Unknown, Srgb, Power };

  Layout layout = Layout::Colour;
  Source source = Source::Png;
  int width = 0, height = 0;  // row 0 is the image's top row
  unsigned max_value = 255;   // a sample's full scale: 255, 65535, or a PNM file's maxval
  bool alpha = false;         // a last channel of alpha (0 transparent .. max_value opaque)
  bool grey_png8 = false;     // an 8-bit (or fewer bits) grey PNG
  FileGamma file_gamma = FileGamma::Unknown;
  double encoding_gamma = 1 / 2.2;  // FileGamma::Power: the file's gAMA value
  // Per pixel: an index (Palette), grey (+ alpha), or red, green, blue (+ alpha).
  std::vector<uint16_t> samples;
  std::vector<std::array<uint8_t, 4>> palette;  // Palette: red, green, blue, alpha (255 opaque)

  int channels() const { return (layout == Layout::Colour ? 3 : 1) + (alpha ? 1 : 0); }
  const uint16_t* pixel(int x, int y) const {
    return samples.data() + (static_cast<size_t>(y) * width + x) * channels();
  }
};

// Reads the file; false with `problem` set ("it is not a PNG file", ...) if it cannot.
bool read_image_file(const std::string& path, ImageFileKind kind, DecodedImage& image, std::string& problem);

}  // namespace povc::trace
