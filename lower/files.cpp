#include "lower/files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace povc::lower {

namespace fs = std::filesystem;

std::optional<fs::path> standard_include_folder() {
  static const std::optional<fs::path> found = []() -> std::optional<fs::path> {
    for (const char* candidate : {"/usr/share/povray-3.7/include", "/usr/local/share/povray-3.7/include",
                                  "/usr/share/povray/include", "/usr/local/share/povray/include"}) {
      std::error_code ec;
      if (fs::is_regular_file(fs::path(candidate) / "colors.inc", ec)) return fs::path(candidate);
    }
    return std::nullopt;
  }();
  return found;
}

std::optional<fs::path> find_include(const std::string& name, const std::string& including_file,
                                     const CompileOptions& options, std::vector<fs::path>& tried) {
  std::error_code ec;
  const fs::path file(name);
  if (file.is_absolute()) {
    tried.push_back(file.parent_path());
    if (fs::is_regular_file(file, ec)) return file;
    return std::nullopt;
  }
  std::vector<fs::path> folders;
  folders.push_back(fs::path(including_file).parent_path());
  folders.push_back(".");
  for (const fs::path& p : options.library_paths) folders.push_back(p);
  if (options.standard_includes) {
    if (auto std_folder = standard_include_folder()) folders.push_back(*std_folder);
  }
  for (fs::path folder : folders) {
    if (folder.empty()) folder = ".";
    if (std::find(tried.begin(), tried.end(), folder) != tried.end()) continue;
    tried.push_back(folder);
    const fs::path candidate = folder / file;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::shared_ptr<const SourceFile> read_file(const std::string& path, std::string& problem) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    problem = "it is a directory";
    return nullptr;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem = errno ? std::strerror(errno) : "it cannot be opened";
    return nullptr;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    problem = "it cannot be read";
    return nullptr;
  }
  return std::make_shared<const SourceFile>(path, text.str());
}

namespace {

// Whether `path` lies in `folder` (after both are made absolute and normal; links are not
// followed: a scene can name only what its folders hold).
bool inside(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path f = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace

bool may_read(const fs::path& path, const fs::path& scene_folder, const CompileOptions& options) {
  if (inside(path, scene_folder.empty() ? fs::path(".") : scene_folder)) return true;
  for (const fs::path& p : options.library_paths)
    if (inside(path, p)) return true;
  if (options.standard_includes) {
    if (auto std_folder = standard_include_folder(); std_folder && inside(path, *std_folder)) return true;
  }
  for (const fs::path& p : options.allow_io)
    if (inside(path, p)) return true;
  return false;
}

bool may_write(const fs::path& path, const CompileOptions& options) {
  if (inside(path, options.output_folder.empty() ? fs::path(".") : options.output_folder)) return true;
  for (const fs::path& p : options.allow_io)
    if (inside(path, p)) return true;
  return false;
}

}  // namespace povc::lower
