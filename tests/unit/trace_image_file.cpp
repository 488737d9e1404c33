// Writing images: quantisation, PNG and PPM contents, and that a failed write leaves nothing
// behind and never damages an existing file.
#include <doctest/doctest.h>
#include <png.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "trace/image_file.h"

using namespace povc::trace;
namespace fs = std::filesystem;

namespace {

// A fresh empty directory for one test, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("povc_trace_test_" + std::to_string(getpid()) + "_" +
                                        std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  size_t entries() const { return std::distance(fs::directory_iterator(path), fs::directory_iterator()); }
};

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Two pixels whose channels exercise clamping and rounding:
// 0 -> 0; 0.5 * 255 + 0.5 = 128 -> 128; 1 -> 255; -1 -> 0; 2 -> 255; 0.2 * 255 + 0.5 = 51.5 -> 51.
Image sample() {
  Image im;
  im.width = 2;
  im.height = 1;
  im.pixels = {{0.0, 0.5, 1.0}, {-1.0, 2.0, 0.2}};
  return im;
}

struct Png {
  int width = 0, height = 0, depth = 0, colour = 0;
  std::vector<unsigned char> data;  // raw rows, 16-bit samples big-endian
};

Png read_png(const std::string& path) {
  Png out;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    FAIL("libpng could not read " << path);
    return out;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  out.depth = png_get_bit_depth(png, info);
  out.colour = png_get_color_type(png, info);
  const size_t row = png_get_rowbytes(png, info);
  out.data.resize(row * out.height);
  for (int j = 0; j < out.height; ++j) png_read_row(png, out.data.data() + j * row, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return out;
}

}  // namespace

TEST_CASE("PPM, 8 bits: header and floor(clamp(c) * 255 + 0.5)") {
  TempDir dir;
  REQUIRE(write_image(sample(), dir / "a.ppm") == "");
  const std::string bytes = read_all(dir / "a.ppm");
  const std::string header = "P6\n2 1\n255\n";
  REQUIRE(bytes.size() == header.size() + 6);
  CHECK(bytes.substr(0, header.size()) == header);
  const std::vector<int> want = {0, 128, 255, 0, 255, 51};
  for (int k = 0; k < 6; ++k) CHECK(static_cast<unsigned char>(bytes[header.size() + k]) == want[k]);
  CHECK(dir.entries() == 1);  // no temporary left behind
}

TEST_CASE("PPM, 16 bits: maxval 65535, big-endian samples") {
  TempDir dir;
  REQUIRE(write_image(sample(), dir / "a.ppm", 16) == "");
  const std::string bytes = read_all(dir / "a.ppm");
  const std::string header = "P6\n2 1\n65535\n";
  REQUIRE(bytes.size() == header.size() + 12);
  CHECK(bytes.substr(0, header.size()) == header);
  // 0.5 * 65535 + 0.5 = 32768 = 0x8000; 0.2 * 65535 + 0.5 = 13107.5 -> 13107 = 0x3333.
  const std::vector<int> want = {0, 0, 0x80, 0x00, 0xFF, 0xFF, 0, 0, 0xFF, 0xFF, 0x33, 0x33};
  for (int k = 0; k < 12; ++k) CHECK(static_cast<unsigned char>(bytes[header.size() + k]) == want[k]);
}

TEST_CASE("PNG, 8 and 16 bits, read back with libpng") {
  TempDir dir;
  REQUIRE(write_image(sample(), dir / "a.png") == "");
  Png p = read_png(dir / "a.png");
  CHECK(p.width == 2);
  CHECK(p.height == 1);
  CHECK(p.depth == 8);
  CHECK(p.colour == PNG_COLOR_TYPE_RGB);
  CHECK(p.data == std::vector<unsigned char>{0, 128, 255, 0, 255, 51});

  REQUIRE(write_image(sample(), dir / "b.png", 16) == "");
  p = read_png(dir / "b.png");
  CHECK(p.depth == 16);
  CHECK(p.data == std::vector<unsigned char>{0, 0, 0x80, 0x00, 0xFF, 0xFF, 0, 0, 0xFF, 0xFF, 0x33, 0x33});
}

TEST_CASE("a name ending in .PPM (any case) is PPM, anything else PNG") {
  TempDir dir;
  REQUIRE(write_image(sample(), dir / "a.PPM") == "");
  CHECK(read_all(dir / "a.PPM").substr(0, 2) == "P6");
  REQUIRE(write_image(sample(), dir / "a.img") == "");
  CHECK(read_all(dir / "a.img").substr(1, 3) == "PNG");
}

TEST_CASE("a successful write replaces an existing file") {
  TempDir dir;
  { std::ofstream(dir / "a.ppm") << "old"; }
  REQUIRE(write_image(sample(), dir / "a.ppm") == "");
  CHECK(read_all(dir / "a.ppm").substr(0, 2) == "P6");
  CHECK(dir.entries() == 1);
}

TEST_CASE("a failed write leaves no file and does not clobber an existing one") {
  TempDir dir;
  // A directory that does not exist.
  CHECK(write_image(sample(), dir / "missing/a.png") != "");
  CHECK(dir.entries() == 0);
  // Bad requests fail before anything is written; an existing file keeps its bytes.
  { std::ofstream(dir / "keep.png") << "keep"; }
  Image empty;
  CHECK(write_image(empty, dir / "keep.png") != "");
  Image broken = sample();
  broken.pixels.pop_back();
  CHECK(write_image(broken, dir / "keep.png") != "");
  CHECK(write_image(sample(), dir / "keep.png", 12) != "");
  CHECK(read_all(dir / "keep.png") == "keep");
  // The target is a directory: refused up front, the directory stays.
  fs::create_directories(dir.path / "taken");
  { std::ofstream(dir / "taken/inside") << "x"; }
  CHECK(write_image(sample(), dir / "taken").find("is a directory") != std::string::npos);
  CHECK(fs::is_directory(dir.path / "taken"));
  CHECK(dir.entries() == 2);  // keep.png and taken: no temporary left
}

// A 5x7 gradient, so that every row differs.
static Image gradient() {
  Image im;
  im.width = 5;
  im.height = 7;
  for (int j = 0; j < im.height; ++j)
    for (int i = 0; i < im.width; ++i) im.pixels.push_back({i / 4.0f, j / 6.0f, 0.5f});
  return im;
}

TEST_CASE("ImageWriter: written in bands, the same bytes as in one go") {
  TempDir dir;
  const Image im = gradient();
  for (const char* name : {"a.png", "a.ppm"}) {
    CAPTURE(name);
    REQUIRE(write_image(im, dir / (std::string("whole_") + name)) == "");
    std::string error;
    auto w = ImageWriter::open(dir / name, im.width, im.height, 8, error);
    REQUIRE(w);
    CHECK(error == "");
    CHECK(w->write_rows(im, 0, 3) == "");
    CHECK(w->write_rows(im, 3, 1) == "");
    CHECK(w->write_rows(im, 4, 3) == "");
    CHECK(w->finish() == "");
    CHECK(read_all(dir / name) == read_all(dir / (std::string("whole_") + name)));
  }
}

TEST_CASE("ImageWriter: an unwritable target fails at open; rows out of order or missing fail") {
  TempDir dir;
  const Image im = gradient();
  std::string error;
  CHECK_FALSE(ImageWriter::open(dir / "missing/a.png", im.width, im.height, 8, error));
  CHECK(error.find("cannot create a file in") != std::string::npos);
  CHECK(dir.entries() == 0);
  {
    auto w = ImageWriter::open(dir / "a.png", im.width, im.height, 8, error);
    REQUIRE(w);
    CHECK(w->write_rows(im, 2, 1) != "");  // row 0 comes first
    CHECK(w->finish() != "");              // and the error sticks
  }
  {
    auto w = ImageWriter::open(dir / "b.png", im.width, im.height, 8, error);
    REQUIRE(w);
    CHECK(w->write_rows(im, 0, 6) == "");
    CHECK(w->finish().find("only 6 of 7 rows") != std::string::npos);
  }
  {
    auto w = ImageWriter::open(dir / "c.png", im.width, im.height, 8, error);
    REQUIRE(w);
    CHECK(w->write_rows(im, 0, 4) == "");
  }                           // dropped unfinished
  CHECK(dir.entries() == 0);  // no file and no temporary left by any of them
}

TEST_CASE("ImageWriter: a symbolic link is written through; the link stays") {
  TempDir dir;
  const Image im = gradient();
  { std::ofstream(dir / "real.png") << "old"; }
  fs::create_symlink("real.png", dir.path / "link.png");  // relative to the link's folder
  REQUIRE(write_image(im, dir / "link.png") == "");
  CHECK(fs::is_symlink(dir.path / "link.png"));
  CHECK(read_all(dir / "real.png").substr(1, 3) == "PNG");
  // A link to a file not there yet creates it, through a chain of two links.
  fs::create_directories(dir.path / "sub");
  fs::create_symlink(dir / "sub/new.png", dir.path / "to_new.png");
  fs::create_symlink("to_new.png", dir.path / "to_to_new.png");
  REQUIRE(write_image(im, dir / "to_to_new.png") == "");
  CHECK(read_all(dir / "sub/new.png").substr(1, 3) == "PNG");
  CHECK(fs::is_symlink(dir.path / "to_new.png"));
  // Links in a loop: an error, and nothing written.
  fs::create_symlink("loop_b.png", dir.path / "loop_a.png");
  fs::create_symlink("loop_a.png", dir.path / "loop_b.png");
  CHECK(write_image(im, dir / "loop_a.png").find("symbolic links") != std::string::npos);
  CHECK(dir.entries() == 7);  // real, link, sub, to_new, to_to_new, loop_a, loop_b
}

TEST_CASE("ImageWriter: never over a file that is not regular, nor over an input") {
  TempDir dir;
  const Image im = gradient();
  std::string error;
  // A named pipe (and so any device): refused at open, left as it is.
  REQUIRE(mkfifo((dir / "pipe.png").c_str(), 0644) == 0);
  CHECK_FALSE(ImageWriter::open(dir / "pipe.png", im.width, im.height, 8, error));
  CHECK(error.find("is a named pipe") != std::string::npos);
  CHECK(fs::is_fifo(dir.path / "pipe.png"));
  CHECK_FALSE(ImageWriter::open("/dev/null", im.width, im.height, 8, error));
  CHECK(error.find("'/dev/null' is a character device") != std::string::npos);
  // The scene, under its own name, under a link, or under another hard link.
  { std::ofstream(dir / "scene.pov") << "sphere { 0, 1 }"; }
  fs::create_symlink("scene.pov", dir.path / "scene_link.png");
  fs::create_hard_link(dir.path / "scene.pov", dir.path / "scene_hard.png");
  const std::vector<std::string> inputs{dir / "scene.pov"};
  for (const std::string& name : {dir / "scene.pov", dir / "scene_link.png", dir / "scene_hard.png"}) {
    CAPTURE(name);
    CHECK_FALSE(ImageWriter::open(name, im.width, im.height, 8, error, inputs));
    CHECK(error.find("the image must not replace it") != std::string::npos);
  }
  CHECK(read_all(dir / "scene.pov") == "sphere { 0, 1 }");
  // Another file in the folder is still fine.
  CHECK(ImageWriter::open(dir / "other.png", im.width, im.height, 8, error, inputs));
  CHECK(dir.entries() == 4);  // pipe, scene, its two other names; no temporary left
}

TEST_CASE("ImageWriter: a write that fails names the file and the system's cause") {
  // A file-size limit makes the write fail as a full disk does, with "File too large" (the
  // signal it would also raise is ignored here, as povc ignores it).
  TempDir dir;
  Image big;
  big.width = 400;
  big.height = 300;
  for (int k = 0; k < big.width * big.height; ++k)
    big.pixels.push_back({(k * 37 % 101) / 100.0f, (k % 7) / 6.0f, (k * 13 % 29) / 28.0f});
  rlimit before;
  REQUIRE(getrlimit(RLIMIT_FSIZE, &before) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = before;
  small.rlim_cur = 4096;
  REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  const std::string png = write_image(big, dir / "big.png", 16), ppm = write_image(big, dir / "big.ppm");
  setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, old_handler);
  CHECK(png == "cannot write '" + dir / "big.png" + "': " + std::strerror(EFBIG));
  CHECK(ppm == "cannot write '" + dir / "big.ppm" + "': " + std::strerror(EFBIG));
  CHECK(dir.entries() == 0);
}

TEST_CASE("remove_temporary_images: the temporary files of the writers open now go") {
  TempDir dir;
  const Image im = gradient();
  std::string error;
  auto a = ImageWriter::open(dir / "a.png", im.width, im.height, 8, error);
  auto b = ImageWriter::open(dir / "b.ppm", im.width, im.height, 8, error);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(dir.entries() == 2);
  remove_temporary_images();
  CHECK(dir.entries() == 0);
  // A finished writer's image is no temporary: it stays.
  auto c = ImageWriter::open(dir / "c.png", im.width, im.height, 8, error);
  REQUIRE(c);
  REQUIRE(c->write_rows(im, 0, im.height) == "");
  REQUIRE(c->finish() == "");
  remove_temporary_images();
  CHECK(fs::exists(dir.path / "c.png"));
}
