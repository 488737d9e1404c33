// The files a scene reads and writes: where #include finds a file, where #fopen may read and
// write, and reading a file into a SourceFile.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ast/source.h"
#include "lower/compile.h"

namespace povc::lower {

// The folder of POV-Ray's standard include files (Debian's povray-includes), found when povc
// runs: the first of the usual places that holds colors.inc, or none.
std::optional<std::filesystem::path> standard_include_folder();

// Where `#include "name"` is found: the including file's folder, the current folder, each
// library path, then the standard include folder. `tried` lists the folders looked in.
std::optional<std::filesystem::path> find_include(const std::string& name, const std::string& including_file,
                                                  const CompileOptions& options,
                                                  std::vector<std::filesystem::path>& tried);

// A whole file, or nothing with `problem` set ("no such file", "a directory", ...).
std::shared_ptr<const SourceFile> read_file(const std::string& path, std::string& problem);

// Whether a scene may read `path` (the scene's folder and the library paths, and --allow-io's),
// or write it (the output image's folder, and --allow-io's).
bool may_read(const std::filesystem::path& path, const std::filesystem::path& scene_folder,
              const CompileOptions& options);
bool may_write(const std::filesystem::path& path, const CompileOptions& options);

}  // namespace povc::lower
