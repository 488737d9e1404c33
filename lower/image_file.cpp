#include "lower/image_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace povc::lower {
namespace {

using K = trace::ImageFileKind;
// IFF, TIFF, BMP (sys), POT, EXR and HDR are not read yet: each is reported as a missing feature where it is named.
constexpr ImageType kTypes[] = {
    {"png", true, K::Png},   {"pgm", true, K::Pgm},   {"ppm", true, K::Ppm},   {"tga", true, K::Tga},
    {"jpeg", true, K::Jpeg}, {"gif", true, K::Gif},  {"iff", false, K::Png},  {"tiff", false, K::Png},
    {"sys", false, K::Png},  {"pot", false, K::Png},  {"exr", false, K::Png},  {"hdr", false, K::Png},
    {"bmp", false, K::Png},
};

}  // namespace

const ImageType* image_type_named(std::string_view word) {
  for (const ImageType& t : kTypes)
    if (t.word == word) return &t;
  return nullptr;
}

const ImageType* image_type_of_file(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".jpg" || ext == ".jpeg") return image_type_named("jpeg");
  if (ext == ".tif" || ext == ".tiff") return image_type_named("tiff");
  if (ext.size() > 1) return image_type_named(std::string_view(ext).substr(1));
  return nullptr;
}

}  // namespace povc::lower
