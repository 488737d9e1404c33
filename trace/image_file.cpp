// PNG through libpng, or binary PPM for a name ending in .ppm. The bytes go to a temporary file
// in the target's directory, which is renamed over the target only once complete, so a failure
// never leaves a partial image nor damages an existing file.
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
void pack_row(const Image& image, int row, int bit_depth, std::vector<unsigned char>& out) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "pixels are read as one run of floats");
  const size_t samples = static_cast<size_t>(image.width) * 3;
  const float* in = &image.pixels[static_cast<size_t>(row) * image.width].x;  // r, g, b, r, ...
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

std::string write_ppm(std::FILE* f, const Image& image, int bit_depth) {
  if (std::fprintf(f, "P6\n%d %d\n%u\n", image.width, image.height, bit_depth == 16 ? 65535u : 255u) < 0)
    return "cannot write the PPM header";
  std::vector<unsigned char> row;
  for (int j = 0; j < image.height; ++j) {
    pack_row(image, j, bit_depth, row);
    if (std::fwrite(row.data(), 1, row.size(), f) != row.size()) return "cannot write the PPM data";
  }
  return {};
}

void png_error_to_message(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void png_ignore_warning(png_structp, png_const_charp) {}

std::string write_png(std::FILE* f, const Image& image, int bit_depth) {
  std::string error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, png_error_to_message, png_ignore_warning);
  if (!png) return "cannot initialise libpng";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "cannot initialise libpng";
  }
  std::vector<unsigned char> row;  // declared before setjmp: its lifetime must span the longjmp
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return error.empty() ? "libpng failed" : "libpng: " + error;
  }
  png_init_io(png, f);
  // Rendered images compress about as well at zlib's fastest level with one cheap filter, and
  // encoding at the default settings took a fifth of a 1024x1024 sphereflake's whole run. After
  // the SUB filter, flat areas are runs of zeros: run-length matching (Z_RLE) is faster still
  // and gave smaller files (sphereflake 1024x1024: 24 ms not 29, 708 KB not 750).
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, image.width, image.height, bit_depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int j = 0; j < image.height; ++j) {
    pack_row(image, j, bit_depth, row);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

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

std::string write_image(const Image& image, const std::string& path, int bit_depth) {
  if (bit_depth != 8 && bit_depth != 16) return fmt::format("unsupported bit depth {} (8 or 16)", bit_depth);
  if (image.width <= 0 || image.height <= 0) return "the image is empty";
  if (image.pixels.size() != static_cast<size_t>(image.width) * image.height)
    return "the image's pixel count does not match its size";
  if (path.empty() || path.back() == '/') return fmt::format("'{}' is not a file name", path);

  // A hidden temporary next to the target, so that rename() stays within one file system.
  std::string temp = directory_of(path) + "/." + base_name(path) + ".XXXXXX";
  const int fd = mkstemp(temp.data());
  if (fd < 0)
    return fmt::format("cannot create a file in '{}': {}", directory_of(path), std::strerror(errno));
  // mkstemp makes the file private; give it the permissions an ordinary new file would get.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);

  std::FILE* f = fdopen(fd, "wb");
  if (!f) {
    const std::string why = std::strerror(errno);
    close(fd);
    unlink(temp.c_str());
    return fmt::format("cannot write '{}': {}", temp, why);
  }
  std::string error = ends_with_ppm(path) ? write_ppm(f, image, bit_depth) : write_png(f, image, bit_depth);
  if (std::fflush(f) != 0 && error.empty())
    error = fmt::format("cannot write '{}': {}", path, std::strerror(errno));
  if (std::fclose(f) != 0 && error.empty())
    error = fmt::format("cannot write '{}': {}", path, std::strerror(errno));
  if (error.empty() && std::rename(temp.c_str(), path.c_str()) != 0)
    error = fmt::format("cannot write '{}': {}", path, std::strerror(errno));
  if (!error.empty()) unlink(temp.c_str());
  return error;
}

}  // namespace povc::trace
