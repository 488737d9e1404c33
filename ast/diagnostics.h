// One diagnostics engine for every stage: errors, warnings and notes with source positions,
// printed in clang's form (file:line:col, the source line, a caret and underline, help lines).
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "ast/source.h"

namespace povc {

enum class Severity { Error, Warning, Note };

struct Note {
  SourceRange range;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;
  std::string message;
  std::vector<std::string> help;  // printed as "= help: ..."
  std::vector<Note> notes;        // printed as their own located "note:" entries
  bool located = true;            // false: no position (a missing file, a bad option)

  Diagnostic& with_help(std::string text) {
    help.push_back(std::move(text));
    return *this;
  }
  Diagnostic& with_note(SourceRange where, std::string text) {
    notes.push_back({where, std::move(text)});
    return *this;
  }
};

class Diagnostics {
 public:
  // Registers a file and returns its id, the value SourceRange::file takes for it.
  uint32_t add_file(std::shared_ptr<const SourceFile> file);
  const SourceFile& file(uint32_t id) const { return *files_.at(id); }

  Diagnostic& error(SourceRange where, std::string message);
  Diagnostic& warning(SourceRange where, std::string message);
  // A diagnostic with no position (a missing file, a bad option).
  Diagnostic& error_unlocated(std::string message);

  // With werror, warnings count (and print) as errors.
  void set_werror(bool on) { werror_ = on; }
  bool werror() const { return werror_; }
  bool has_errors() const;
  size_t error_count() const;
  size_t warning_count() const;
  const std::vector<Diagnostic>& all() const { return list_; }
  // A diagnostic already reported, for a later pass to complete (lower/ adds a note when a
  // name used undeclared is declared further on).
  Diagnostic& at(size_t index) { return list_.at(index); }
  // Moves the diagnostics of `later` (reported against this engine's files) after these.
  void append(Diagnostics&& later);

  // Prints every diagnostic in the order reported.
  void print(std::ostream& out) const;
  std::string format(const Diagnostic& d) const;

 private:
  void format_located(std::string& out, Severity sev, SourceRange range, const std::string& message,
                      bool located) const;

  std::vector<std::shared_ptr<const SourceFile>> files_;
  std::vector<Diagnostic> list_;
  bool werror_ = false;
};

}  // namespace povc
