// Writes an image as PNG (8 or 16 bits) or, for a name ending in .ppm, as binary PPM. The file is
// written under a temporary name and renamed, so a failed run never leaves a partial image.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "trace/render.h"

namespace povc::trace {

// An image file written band by band while the image is rendered, so that encoding overlaps
// rendering, and a target that cannot be written is known before any rendering starts.
class ImageWriter {
 public:
  // Creates the temporary file next to `path` and writes the header. Returns null and sets
  // `error` if that fails or the arguments are bad.
  static std::unique_ptr<ImageWriter> open(const std::string& path, int width, int height, int bit_depth,
                                           std::string& error);
  // Without finish(), the temporary file is removed.
  ~ImageWriter();
  ImageWriter(const ImageWriter&) = delete;
  ImageWriter& operator=(const ImageWriter&) = delete;

  // The next rows: they must follow the rows written so far. Returns an empty string, or what
  // went wrong (then every later call fails the same way).
  std::string write_rows(const Rows& rows);
  // Rows [first, first + count) of a whole image.
  std::string write_rows(const Image& image, int first, int count);
  // Completes the file and renames it over the target; all rows must have been written.
  std::string finish();

  class Encoder;  // PNG or PPM, in image_file.cpp

 private:
  ImageWriter() = default;

  std::string path_, temp_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<Encoder> encoder_;
  int width_ = 0, height_ = 0, bit_depth_ = 8, rows_done_ = 0;
  std::vector<unsigned char> row_;  // one row packed for the encoder
  std::string error_;
};

// The whole image at once. Returns an empty string on success, else what went wrong.
std::string write_image(const Image& image, const std::string& path, int bit_depth = 8);

}  // namespace povc::trace
