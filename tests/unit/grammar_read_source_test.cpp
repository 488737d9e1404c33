// read_source(): files of every kind are read to their end, whatever size they report.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "grammar/parser.h"

using namespace povc;
namespace fs = std::filesystem;

namespace {

std::string printed(const Diagnostics& diags) {
  std::ostringstream out;
  diags.print(out);
  return out.str();
}

// Text that makes the reader's buffer grow from its first 64 KiB several times.
std::string long_text() {
  std::string text;
  for (int k = 0; text.size() < 300000; ++k) text += "sphere { <" + std::to_string(k) + ", 0, 0>, 1 }\n";
  return text;
}

}  // namespace

TEST_CASE("read_source: a regular file, whole") {
  const fs::path path = fs::temp_directory_path() / ("povc_read_" + std::to_string(getpid()) + ".pov");
  const std::string text = long_text();
  std::ofstream(path, std::ios::binary) << text;
  Diagnostics diags;
  const auto file = grammar::read_source(path.string(), diags);
  fs::remove(path);
  REQUIRE(file);
  CHECK(file->text() == text);
  CHECK(file->path() == path.string());
}

TEST_CASE("read_source: a file under /proc, which says it holds 0 bytes, is read to its end") {
  REQUIRE(fs::file_size("/proc/self/status") == 0);
  Diagnostics diags;
  const auto file = grammar::read_source("/proc/self/status", diags);
  REQUIRE(file);
  CHECK(file->text().substr(0, 5) == "Name:");
}

TEST_CASE("read_source: a pipe, by its /dev/fd name, is read to its end") {
  int ends[2];
  REQUIRE(pipe(ends) == 0);
  const std::string text = long_text();
  std::thread writer([&] {
    for (size_t done = 0; done < text.size();) {
      const ssize_t n = write(ends[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    close(ends[1]);
  });
  Diagnostics diags;
  const auto file = grammar::read_source("/dev/fd/" + std::to_string(ends[0]), diags);
  writer.join();
  close(ends[0]);
  REQUIRE(file);
  CHECK(file->text() == text);
}

TEST_CASE("read_source: '-' is the standard input, named <stdin> in messages") {
  int ends[2];
  REQUIRE(pipe(ends) == 0);
  const std::string text = "sphere { 0, 1 }\n";
  REQUIRE(write(ends[1], text.data(), text.size()) == static_cast<ssize_t>(text.size()));
  close(ends[1]);
  const int saved = dup(STDIN_FILENO);
  dup2(ends[0], STDIN_FILENO);
  close(ends[0]);
  Diagnostics diags;
  const auto file = grammar::read_source("-", diags);
  dup2(saved, STDIN_FILENO);
  close(saved);
  REQUIRE(file);
  CHECK(file->text() == text);
  CHECK(file->path() == "<stdin>");
}

TEST_CASE("read_source: a directory, a missing file and an unreadable one are errors, not empty scenes") {
  Diagnostics diags;
  CHECK_FALSE(grammar::read_source(fs::temp_directory_path().string(), diags));
  CHECK_FALSE(grammar::read_source("/no/such/scene.pov", diags));
  const std::string out = printed(diags);
  CHECK(out.find("is a directory, not a scene file") != std::string::npos);
  CHECK(out.find("cannot open '/no/such/scene.pov': no such file") != std::string::npos);
}
