// Writes an image as PNG (8 or 16 bits) or, for a name ending in .ppm, as binary PPM. The file is
// written under a temporary name and renamed, so a failed run never leaves a partial image.
//
// What an image may replace: a new file, or an existing regular file that is none of the inputs
// it was made from. A symbolic link is written through: the image replaces the file the link
// points to (a link to a missing file creates it), and the link stays.
#pragma once

#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "trace/render.h"

namespace povc::trace {

// An image file written band by band while the image is rendered, so that encoding overlaps
// rendering, and a target that cannot be written is known before any rendering starts.
class ImageWriter {
 public:
  // Creates the temporary file next to the file `path` names and writes the header. Returns
  // null and sets `error` if that fails, if the arguments are bad, or if the file is one the
  // image must not replace: not a regular file, or the same file as one of `inputs` (the scene,
  // and whatever it read), under whatever name.
  static std::unique_ptr<ImageWriter> open(const std::string& path, int width, int height, int bit_depth,
                                           std::string& error, std::span<const std::string> inputs = {});
  // Without finish(), the temporary file is removed.
  ~ImageWriter();
  ImageWriter(const ImageWriter&) = delete;
  ImageWriter& operator=(const ImageWriter&) = delete;

  // Each clamped channel is raised to `exponent` before it is quantised (ir::Settings::
  // output_gamma); 1, the default, writes the values as they are.
  void set_gamma(double exponent) { gamma_ = exponent; }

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
  // Sets the error "cannot write PATH: CAUSE" for a cause that is not empty; returns the error.
  std::string fail(const std::string& cause);

  std::string path_;    // as given, for messages
  std::string target_;  // the file replaced: path_, its symbolic links followed
  std::string temp_;
  int temp_slot_ = -1;  // where remove_temporary_images() finds temp_, if anywhere
  std::FILE* file_ = nullptr;
  std::unique_ptr<Encoder> encoder_;
  int width_ = 0, height_ = 0, bit_depth_ = 8, rows_done_ = 0;
  double gamma_ = 1;
  std::vector<unsigned char> row_;  // one row packed for the encoder
  std::string error_;
};

// Removes the temporary file of every ImageWriter open now: for a signal handler, before the
// process ends. Async-signal-safe.
void remove_temporary_images() noexcept;

// The whole image at once. Returns an empty string on success, else what went wrong.
std::string write_image(const Image& image, const std::string& path, int bit_depth = 8);

}  // namespace povc::trace
