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
#include <atomic>
#include <cerrno>
#include <climits>
#include <cmath>
#include <csetjmp>
#include <csignal>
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
void pack_row(const glm::vec3* row, int width, int bit_depth, double gamma, std::vector<unsigned char>& out) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "pixels are read as one run of floats");
  const size_t samples = static_cast<size_t>(width) * 3;
  const float* in = &row->x;  // r, g, b, r, ...
  std::vector<float> encoded;
  if (gamma != 1) {
    encoded.resize(samples);
    for (size_t s = 0; s < samples; ++s) {
      const double c = in[s] > 0 ? (in[s] < 1 ? in[s] : 1.0) : 0.0;
      encoded[s] = static_cast<float>(std::pow(c, gamma));
    }
    in = encoded.data();
  }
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

// Each step returns an empty string, or the cause of its failure (the system's, where it has
// one: "No space left on device"), which ImageWriter puts after the file's name.
class ImageWriter::Encoder {
 public:
  virtual ~Encoder() = default;
  virtual std::string start(std::FILE* f, int width, int height, int bit_depth) = 0;
  // One row of packed samples (pack_row's).
  virtual std::string row(const std::vector<unsigned char>& samples) = 0;
  virtual std::string end() = 0;
};

namespace {

std::string system_cause(int error) { return error ? std::strerror(error) : "the write failed"; }

class PpmEncoder final : public ImageWriter::Encoder {
 public:
  std::string start(std::FILE* f, int width, int height, int bit_depth) override {
    f_ = f;
    if (std::fprintf(f, "P6\n%d %d\n%u\n", width, height, bit_depth == 16 ? 65535u : 255u) < 0)
      return system_cause(errno);
    return {};
  }
  std::string row(const std::vector<unsigned char>& samples) override {
    if (std::fwrite(samples.data(), 1, samples.size(), f_) != samples.size()) return system_cause(errno);
    return {};
  }
  std::string end() override { return {}; }

 private:
  std::FILE* f_ = nullptr;
};

// libpng reports errors by longjmp to the last setjmp: each call into it sets its own. Its bytes
// go out through write_bytes(), which keeps the system's cause of a failed write: libpng's own
// message for it is only "Write Error".
class PngEncoder final : public ImageWriter::Encoder {
 public:
  ~PngEncoder() override {
    if (png_) png_destroy_write_struct(&png_, info_ ? &info_ : nullptr);
  }

  std::string start(std::FILE* f, int width, int height, int bit_depth) override {
    f_ = f;
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
    if (!png_) return "cannot initialise libpng";
    info_ = png_create_info_struct(png_);
    if (!info_) return "cannot initialise libpng";
    if (setjmp(png_jmpbuf(png_))) return failure();
    png_set_write_fn(png_, this, write_bytes, flush_bytes);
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
  static PngEncoder& of(png_structp png) { return *static_cast<PngEncoder*>(png_get_io_ptr(png)); }
  static void on_error(png_structp png, png_const_charp message) {
    static_cast<PngEncoder*>(png_get_error_ptr(png))->message_ = message;
    png_longjmp(png, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}
  static void write_bytes(png_structp png, png_bytep data, size_t size) {
    PngEncoder& self = of(png);
    if (std::fwrite(data, 1, size, self.f_) != size) {
      self.write_errno_ = errno ? errno : EIO;
      png_error(png, "write error");
    }
  }
  static void flush_bytes(png_structp png) {
    PngEncoder& self = of(png);
    if (std::fflush(self.f_) != 0) {
      self.write_errno_ = errno ? errno : EIO;
      png_error(png, "write error");
    }
  }
  std::string failure() const {
    if (write_errno_) return system_cause(write_errno_);
    return message_.empty() ? "libpng failed" : "libpng: " + message_;
  }

  std::FILE* f_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::string message_;
  int write_errno_ = 0;  // the cause of a failed write, if one failed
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

// The file `path` names: its symbolic links followed one by one (a relative target is relative
// to its link's folder) to a name that is not a link, which may not exist yet. Empty if the
// links go round in a loop.
std::string follow_links(const std::string& path) {
  std::string name = path;
  for (int links = 0; links < 40; ++links) {
    struct stat st;
    if (lstat(name.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return name;
    std::string target(PATH_MAX, '\0');
    const ssize_t size = readlink(name.c_str(), target.data(), target.size());
    if (size <= 0) return name;  // not a link after all (replaced meanwhile): as it is
    target.resize(static_cast<size_t>(size));
    name = target.front() == '/' ? target : directory_of(name) + "/" + target;
  }
  return {};
}

const char* kind_of(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "not a regular file";
}

// The temporary files of the writers open now, where a signal handler can find them: a slot is
// claimed, filled and released with atomic operations only, which the handler may read.
constexpr int kFree = 0, kFilling = 1, kHeld = 2;
struct TempSlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
TempSlot temp_slots[16];
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler reads the slots' states");

// mkstemp() on a claimed slot's copy of `pattern`, with every signal held off meanwhile on this
// thread, so that a handler never runs here while the slot is being filled (a handler on
// another thread waits for it). Returns the file descriptor and sets `slot` (-1 if no slot was
// free, or the name too long for one: then the file is made unregistered).
int make_temporary(std::string& pattern, int& slot) {
  sigset_t all, before;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &before);
  slot = -1;
  if (pattern.size() < PATH_MAX) {
    for (int k = 0; k < static_cast<int>(std::size(temp_slots)) && slot < 0; ++k) {
      int expected = kFree;
      if (temp_slots[k].state.compare_exchange_strong(expected, kFilling)) slot = k;
    }
  }
  int fd;
  if (slot >= 0) {
    TempSlot& s = temp_slots[slot];
    std::memcpy(s.path, pattern.c_str(), pattern.size() + 1);
    fd = mkstemp(s.path);
    const int saved = errno;
    pattern = s.path;
    s.state.store(fd >= 0 ? kHeld : kFree);
    if (fd < 0) slot = -1;
    errno = saved;
  } else {
    fd = mkstemp(pattern.data());
  }
  const int saved = errno;
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  errno = saved;
  return fd;
}

void release_temporary(int slot) {
  if (slot >= 0) temp_slots[slot].state.store(kFree);
}

}  // namespace

void remove_temporary_images() noexcept {
  for (TempSlot& s : temp_slots) {
    int state;
    while ((state = s.state.load()) == kFilling) {
    }
    if (state == kHeld) unlink(s.path);
  }
}

std::unique_ptr<ImageWriter> ImageWriter::open(const std::string& path, int width, int height, int bit_depth,
                                               std::string& error, std::span<const std::string> inputs) {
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
  const std::string target = follow_links(path);
  if (target.empty()) {
    error = fmt::format("cannot write '{}': {}", path, std::strerror(ELOOP));
    return nullptr;
  }
  // Known before any rendering: rename() would refuse a directory only at the end, and would
  // replace a device or a pipe with a file.
  struct stat existing;
  if (stat(target.c_str(), &existing) == 0) {
    if (S_ISDIR(existing.st_mode)) {
      error = fmt::format("'{}' is a directory", path);
      return nullptr;
    }
    if (!S_ISREG(existing.st_mode)) {
      error = fmt::format("'{}' is {}: povc writes an image only to a regular file, new or replaced", path,
                          kind_of(existing.st_mode));
      return nullptr;
    }
    for (const std::string& input : inputs) {
      struct stat in;
      if (stat(input.c_str(), &in) == 0 && in.st_dev == existing.st_dev && in.st_ino == existing.st_ino) {
        error = input == path
                    ? fmt::format("'{}' is read by the scene: the image must not replace it", path)
                    : fmt::format(
                          "'{}' is the same file as '{}', which the scene reads: the image must not "
                          "replace it",
                          path, input);
        return nullptr;
      }
    }
  }
  // A hidden temporary next to the target, so that rename() stays within one file system.
  std::string temp = directory_of(target) + "/." + base_name(target) + ".XXXXXX";
  int slot = -1;
  const int fd = make_temporary(temp, slot);
  if (fd < 0) {
    error = fmt::format("cannot create a file in '{}': {}", directory_of(target), std::strerror(errno));
    return nullptr;
  }
  // mkstemp makes the file private; give it the permissions an ordinary new file would get.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  std::unique_ptr<ImageWriter> w(new ImageWriter());
  w->path_ = path;
  w->target_ = target;
  w->temp_ = temp;
  w->temp_slot_ = slot;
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
  error = w->fail(w->encoder_->start(w->file_, width, height, bit_depth));
  if (!error.empty()) return nullptr;
  return w;
}

ImageWriter::~ImageWriter() {
  encoder_.reset();
  if (file_) std::fclose(file_);
  if (!temp_.empty()) unlink(temp_.c_str());
  release_temporary(temp_slot_);
}

std::string ImageWriter::fail(const std::string& cause) {
  if (cause.empty()) return {};
  return error_ = fmt::format("cannot write '{}': {}", path_, cause);
}

std::string ImageWriter::write_rows(const Rows& rows) {
  if (!error_.empty()) return error_;
  if (rows.width != width_) return error_ = "the rows' width does not match the file's";
  if (rows.count > 0 && !rows.pixels) return error_ = "the rows hold no pixels";
  if (rows.first != rows_done_ || rows.count < 0 || rows.first + rows.count > height_)
    return error_ = fmt::format("rows {} to {} are out of order", rows.first, rows.first + rows.count - 1);
  for (int j = 0; j < rows.count && error_.empty(); ++j) {
    pack_row(rows.pixels + static_cast<size_t>(j) * width_, width_, bit_depth_, gamma_, row_);
    fail(encoder_->row(row_));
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
  fail(encoder_->end());
  encoder_.reset();
  if (std::fflush(file_) != 0 && error_.empty()) fail(std::strerror(errno));
  if (std::fclose(file_) != 0 && error_.empty()) fail(std::strerror(errno));
  file_ = nullptr;
  // The target again, just before it is replaced: a device or a pipe put there since open()
  // is left alone.
  struct stat existing;
  if (error_.empty() && stat(target_.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode))
    error_ = fmt::format("'{}' became {} while the image was made: it is left as it is", path_,
                         kind_of(existing.st_mode));
  if (error_.empty() && std::rename(temp_.c_str(), target_.c_str()) != 0) fail(std::strerror(errno));
  if (error_.empty()) {
    temp_.clear();  // renamed: nothing left to remove
    release_temporary(temp_slot_);
    temp_slot_ = -1;
  }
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
