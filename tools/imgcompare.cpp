// imgcompare: compares two PNG images pixel by pixel, as the conformance tests need.
//
//   imgcompare A.png B.png [--max-bad-fraction 0.005] [--max-mean 0.1] [--tolerance 2]
//                          [--diff out.png]
//
// Both images are read as RGB (8 or 16 bits per channel; palette and grey images are expanded,
// an alpha channel is ignored). Differences are measured in 8-bit levels (a 16-bit sample v
// counts as v / 257 levels), so an 8-bit and a 16-bit image can be compared.
//  - a pixel is "bad" when any of its channels differs by more than --tolerance levels;
//  - the mean is the mean absolute difference over all channels of all pixels, in levels.
// Prints one line, e.g.
//   bad pixels 0.12% (23 of 19200), mean abs diff 0.031 levels, max 7
// Exit status: 0 when the bad fraction <= --max-bad-fraction and the mean <= --max-mean,
// 1 otherwise (also when the sizes differ), 2 on a usage or I/O error.
// --diff writes an RGB image: a dimmed grey copy of A, with bad pixels in red (brighter for a
// larger difference).

#include <fmt/core.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

struct Image {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    int bit_depth = 8;
    std::vector<double> rgb; // width*height*3 samples, in 8-bit levels (0..255)
};

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// Reads a PNG into RGB samples in 8-bit levels. Returns an error message on failure.
std::optional<std::string> read_png(const std::string& path, Image& out) {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) return fmt::format("cannot open '{}'", path);
    png_byte signature[8];
    if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
        return fmt::format("'{}' is not a PNG file", path);

    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return std::string("out of memory");
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        return std::string("out of memory");
    }
    // Everything that must survive a longjmp lives outside this frame's automatic variables
    // that are modified after setjmp.
    std::vector<png_byte> pixels;
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return fmt::format("'{}' is a damaged PNG file", path);
    }
    png_init_io(png, file.get());
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);

    const png_uint_32 width = png_get_image_width(png, info);
    const png_uint_32 height = png_get_image_height(png, info);
    const int color_type = png_get_color_type(png, info);
    int bit_depth = png_get_bit_depth(png, info);

    if (color_type == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(png);
        bit_depth = 8;
    }
    if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
        bit_depth = 8;
    }
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (color_type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
    if (bit_depth == 16) png_set_swap(png); // little-endian 16-bit samples for reading below
    png_read_update_info(png, info);

    const std::size_t rowbytes = png_get_rowbytes(png, info);
    const int channels = png_get_channels(png, info);
    if (channels != 3) {
        png_destroy_read_struct(&png, &info, nullptr);
        return fmt::format("'{}': unexpected channel layout ({} channels)", path, channels);
    }
    pixels.resize(rowbytes * height);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = pixels.data() + y * rowbytes;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);

    out.width = width;
    out.height = height;
    out.bit_depth = bit_depth;
    out.rgb.resize(std::size_t(width) * height * 3);
    for (png_uint_32 y = 0; y < height; ++y) {
        const png_byte* row = rows[y];
        for (std::size_t i = 0; i < std::size_t(width) * 3; ++i) {
            double v;
            if (bit_depth == 16) {
                const unsigned s = unsigned(row[2 * i]) | (unsigned(row[2 * i + 1]) << 8);
                v = s / 257.0;
            } else {
                v = row[i];
            }
            out.rgb[std::size_t(y) * width * 3 + i] = v;
        }
    }
    return std::nullopt;
}

std::optional<std::string> write_png(const std::string& path, std::uint32_t width,
                                     std::uint32_t height, const std::vector<png_byte>& rgb) {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
    if (!file) return fmt::format("cannot write '{}'", path);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return std::string("out of memory");
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return std::string("out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return fmt::format("error while writing '{}'", path);
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (std::uint32_t y = 0; y < height; ++y)
        png_write_row(png, rgb.data() + std::size_t(y) * width * 3);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return std::nullopt;
}

void usage() {
    std::fputs("usage: imgcompare A.png B.png [--max-bad-fraction F] [--max-mean M] "
               "[--tolerance T] [--diff OUT.png]\n"
               "  defaults: --max-bad-fraction 0.005 --max-mean 0.1 --tolerance 2\n"
               "  exit 0: within bounds, 1: not (or sizes differ), 2: usage or I/O error\n",
               stderr);
}

bool parse_number(std::string_view text, double& value) {
    std::string s(text);
    char* end = nullptr;
    value = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size() && std::isfinite(value) && value >= 0;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    double max_bad_fraction = 0.005;
    double max_mean = 0.1;
    double tolerance = 2;
    std::string diff_path;

    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (arg == "-h" || arg == "--help") {
            usage();
            return 0;
        }
        if (arg.size() > 2 && arg.substr(0, 2) == "--") {
            std::string_view name = arg;
            std::string_view value;
            bool have_value = false;
            if (auto eq = arg.find('='); eq != std::string_view::npos) {
                name = arg.substr(0, eq);
                value = arg.substr(eq + 1);
                have_value = true;
            } else if (i + 1 < argc) {
                value = argv[i + 1];
            }
            auto take_number = [&](double& target) {
                if (!have_value && i + 1 >= argc) {
                    fmt::print(stderr, "imgcompare: {} needs a value\n", name);
                    return false;
                }
                if (!parse_number(value, target)) {
                    fmt::print(stderr, "imgcompare: bad value '{}' for {}\n", value, name);
                    return false;
                }
                if (!have_value) ++i;
                return true;
            };
            if (name == "--max-bad-fraction") {
                if (!take_number(max_bad_fraction)) return 2;
            } else if (name == "--max-mean") {
                if (!take_number(max_mean)) return 2;
            } else if (name == "--tolerance") {
                if (!take_number(tolerance)) return 2;
            } else if (name == "--diff") {
                if (!have_value && i + 1 >= argc) {
                    fmt::print(stderr, "imgcompare: --diff needs a file name\n");
                    return 2;
                }
                diff_path = std::string(value);
                if (!have_value) ++i;
            } else {
                fmt::print(stderr, "imgcompare: unknown option '{}'\n", arg);
                usage();
                return 2;
            }
        } else {
            files.emplace_back(arg);
        }
    }
    if (files.size() != 2) {
        usage();
        return 2;
    }

    Image a, b;
    for (int k = 0; k < 2; ++k) {
        if (auto err = read_png(files[k], k == 0 ? a : b)) {
            fmt::print(stderr, "imgcompare: {}\n", *err);
            return 2;
        }
    }
    if (a.width != b.width || a.height != b.height) {
        fmt::print("size mismatch: {} is {}x{}, {} is {}x{}\n", files[0], a.width, a.height,
                   files[1], b.width, b.height);
        return 1;
    }

    const std::size_t npixels = std::size_t(a.width) * a.height;
    std::size_t bad = 0;
    double sum = 0;
    double max_diff = 0;
    std::vector<png_byte> diff;
    if (!diff_path.empty()) diff.resize(npixels * 3);
    for (std::size_t p = 0; p < npixels; ++p) {
        double pixel_max = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = std::fabs(a.rgb[p * 3 + c] - b.rgb[p * 3 + c]);
            sum += d;
            pixel_max = std::max(pixel_max, d);
        }
        max_diff = std::max(max_diff, pixel_max);
        const bool is_bad = pixel_max > tolerance + 1e-9;
        if (is_bad) ++bad;
        if (!diff.empty()) {
            png_byte* out = &diff[p * 3];
            if (is_bad) {
                out[0] = png_byte(std::min(255.0, 128.0 + 4.0 * pixel_max));
                out[1] = 0;
                out[2] = 0;
            } else {
                const double grey =
                    0.3 * (0.299 * a.rgb[p * 3] + 0.587 * a.rgb[p * 3 + 1] + 0.114 * a.rgb[p * 3 + 2]);
                const auto g = png_byte(std::clamp(grey + 0.5, 0.0, 255.0));
                out[0] = out[1] = out[2] = g;
            }
        }
    }
    const double mean = npixels ? sum / double(npixels * 3) : 0.0;
    const double bad_fraction = npixels ? double(bad) / double(npixels) : 0.0;
    const bool integral = a.bit_depth != 16 && b.bit_depth != 16;
    fmt::print("bad pixels {:.2f}% ({} of {}), mean abs diff {:.3f} levels, max {}\n",
               100.0 * bad_fraction, bad, npixels, mean,
               integral ? fmt::format("{}", int(max_diff)) : fmt::format("{:.2f}", max_diff));

    if (!diff_path.empty()) {
        if (auto err = write_png(diff_path, a.width, a.height, diff)) {
            fmt::print(stderr, "imgcompare: {}\n", *err);
            return 2;
        }
    }
    const bool pass = bad_fraction <= max_bad_fraction && mean <= max_mean;
    if (!pass)
        fmt::print("FAIL: allowed at most {:.2f}% bad pixels (tolerance {} levels) and mean {} levels\n",
                   100.0 * max_bad_fraction, tolerance, max_mean);
    return pass ? 0 : 1;
}
