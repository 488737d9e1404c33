// PNG through libpng, or binary PPM for a name ending in .ppm, band by band. The bytes go to a
// temporary file in the target's directory, which is renamed over the target only once
// complete, so a failure never leaves a partial image nor damages an existing file.
#include "trace/image_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "trace/quantise.h"

namespace povc::trace {
namespace {

bool ends_with_ppm(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".ppm";
}

// One row of samples, big-endian for 16 bits (as both PNG and PPM want).
void pack_row(const glm::vec3* row, int width, int bit_depth, std::vector<unsigned char>& out) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "pixels are read as one run of floats");
  const size_t samples = static_cast<size_t>(width) * 3;
  const float* in = &row->x;  // r, g, b, r, ...
  out.resize(samples * (bit_depth / 8));
  unsigned char* o = out.data();
  if (bit_depth == 16) {
    for (size_t s = 0; s < samples; ++s) {
      const unsigned v = quantise(in[s], 65535u);
      o[2 * s] = static_cast<unsigned char>(v >> 8);
      o[2 * s + 1] = static_cast<unsigned char>(v);
    }
  } else {
    for (size_t s = 0; s < samples; ++s) o[s] = static_cast<unsigned char>(quantise(in[s], 255u));
  }
}

}  // namespace

class ImageWriter::Encoder {
 public:
  virtual ~Encoder() = default;
  virtual std::string start(std::FILE* f, int width, int height, int bit_depth) = 0;
  // One row of packed samples (pack_row's).
  virtual std::string row(const std::vector<unsigned char>& samples) = 0;
  virtual std::string end() = 0;
};

namespace {

class PpmEncoder final : public ImageWriter::Encoder {
 public:
  std::string start(std::FILE* f, int width, int height, int bit_depth) override {
    f_ = f;
    if (std::fprintf(f, "P6\n%d %d\n%u\n", width, height, bit_depth == 16 ? 65535u : 255u) < 0)
      return "cannot write the PPM header";
    return {};
  }
  std::string row(const std::vector<unsigned char>& samples) override {
    if (std::fwrite(samples.data(), 1, samples.size(), f_) != samples.size())
      return "cannot write the PPM data";
    return {};
  }
  std::string end() override { return {}; }

 private:
  std::FILE* f_ = nullptr;
};

void png_error_to_message(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void png_ignore_warning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp to the last setjmp: each call into it sets its own.
class PngEncoder final : public ImageWriter::Encoder {
 public:
  ~PngEncoder() override {
    if (png_) png_destroy_write_struct(&png_, info_ ? &info_ : nullptr);
  }

  std::string start(std::FILE* f, int width, int height, int bit_depth) override {
    png_ =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &message_, png_error_to_message, png_ignore_warning);
    if (!png_) return "cannot initialise libpng";
    info_ = png_create_info_struct(png_);
    if (!info_) return "cannot initialise libpng";
    if (setjmp(png_jmpbuf(png_))) return failure();
    png_init_io(png_, f);
    // Rendered images compress about as well at zlib's fastest level with one cheap filter, and
    // the default settings made encoding a large share of a run. After the SUB filter, flat
    // areas are runs of zeros, which run-length matching (Z_RLE) finds faster, in smaller files.
    png_set_compression_level(png_, 1);
    png_set_compression_strategy(png_, Z_RLE);
    png_set_filter(png_, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_IHDR(png_, info_, width, height, bit_depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png_, info_);
    return {};
  }
  std::string row(const std::vector<unsigned char>& samples) override {
    if (setjmp(png_jmpbuf(png_))) return failure();
    png_write_row(png_, samples.data());
    return {};
  }
  std::string end() override {
    if (setjmp(png_jmpbuf(png_))) return failure();
    png_write_end(png_, nullptr);
    return {};
  }

 private:
  std::string failure() const { return message_.empty() ? "libpng failed" : "libpng: " + message_; }

  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::string message_;
};

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::unique_ptr<ImageWriter> ImageWriter::open(const std::string& path, int width, int height, int bit_depth,
                                               std::string& error) {
  if (bit_depth != 8 && bit_depth != 16) {
    error = fmt::format("unsupported bit depth {} (8 or 16)", bit_depth);
    return nullptr;
  }
  if (width <= 0 || height <= 0) {
    error = "the image is empty";
    return nullptr;
  }
  if (path.empty() || path.back() == '/') {
    error = fmt::format("'{}' is not a file name", path);
    return nullptr;
  }
  // Known before any rendering: rename() would refuse it only at the end.
  struct stat target;
  if (stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) {
    error = fmt::format("'{}' is a directory", path);
    return nullptr;
  }
  // A hidden temporary next to the target, so that rename() stays within one file system.
  std::string temp = directory_of(path) + "/." + base_name(path) + ".XXXXXX";
  const int fd = mkstemp(temp.data());
  if (fd < 0) {
    error = fmt::format("cannot create a file in '{}': {}", directory_of(path), std::strerror(errno));
    return nullptr;
  }
  // mkstemp makes the file private; give it the permissions an ordinary new file would get.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  std::unique_ptr<ImageWriter> w(new ImageWriter());
  w->path_ = path;
  w->temp_ = temp;
  w->file_ = fdopen(fd, "wb");
  if (!w->file_) {
    error = fmt::format("cannot write '{}': {}", temp, std::strerror(errno));
    close(fd);
    return nullptr;  // the destructor removes the temporary file
  }
  w->width_ = width;
  w->height_ = height;
  w->bit_depth_ = bit_depth;
  if (ends_with_ppm(path))
    w->encoder_ = std::make_unique<PpmEncoder>();
  else
    w->encoder_ = std::make_unique<PngEncoder>();
  error = w->encoder_->start(w->file_, width, height, bit_depth);
  if (!error.empty()) return nullptr;
  return w;
}

ImageWriter::~ImageWriter() {
  encoder_.reset();
  if (file_) std::fclose(file_);
  if (!temp_.empty()) unlink(temp_.c_str());
}

std::string ImageWriter::write_rows(const Rows& rows) {
  if (!error_.empty()) return error_;
  if (rows.width != width_) return error_ = "the rows' width does not match the file's";
  if (rows.count > 0 && !rows.pixels) return error_ = "the rows hold no pixels";
  if (rows.first != rows_done_ || rows.count < 0 || rows.first + rows.count > height_)
    return error_ = fmt::format("rows {} to {} are out of order", rows.first, rows.first + rows.count - 1);
  for (int j = 0; j < rows.count && error_.empty(); ++j) {
    pack_row(rows.pixels + static_cast<size_t>(j) * width_, width_, bit_depth_, row_);
    error_ = encoder_->row(row_);
  }
  rows_done_ += rows.count;
  return error_;
}

std::string ImageWriter::write_rows(const Image& image, int first, int count) {
  if (!error_.empty()) return error_;
  if (image.width != width_ || image.height != height_ ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height)
    return error_ = "the image's size does not match the file's";
  if (first < 0 || count < 0 || first + count > height_)
    return error_ = fmt::format("rows {} to {} are out of order", first, first + count - 1);
  return write_rows(rows_of(image, first, count));
}

std::string ImageWriter::finish() {
  if (!error_.empty()) return error_;
  if (rows_done_ != height_)
    return error_ = fmt::format("only {} of {} rows were written", rows_done_, height_);
  error_ = encoder_->end();
  encoder_.reset();
  if (std::fflush(file_) != 0 && error_.empty())
    error_ = fmt::format("cannot write '{}': {}", path_, std::strerror(errno));
  if (std::fclose(file_) != 0 && error_.empty())
    error_ = fmt::format("cannot write '{}': {}", path_, std::strerror(errno));
  file_ = nullptr;
  if (error_.empty() && std::rename(temp_.c_str(), path_.c_str()) != 0)
    error_ = fmt::format("cannot write '{}': {}", path_, std::strerror(errno));
  if (error_.empty()) temp_.clear();  // renamed: nothing left to remove
  return error_;
}

std::string write_image(const Image& image, const std::string& path, int bit_depth) {
  if (image.pixels.size() != static_cast<size_t>(std::max(0, image.width)) * std::max(0, image.height))
    return "the image's pixel count does not match its size";
  std::string error;
  auto writer = ImageWriter::open(path, image.width, image.height, bit_depth, error);
  if (!writer) return error;
  error = writer->write_rows(image, 0, image.height);
  return error.empty() ? writer->finish() : error;
}

}  // namespace povc::trace
