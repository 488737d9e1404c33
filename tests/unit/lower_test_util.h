// Small helpers shared by the lower/ unit tests: a scene text compiled by compile_text(), its
// IR, its #debug output and its diagnostics as text.
#pragma once

#include <doctest/doctest.h>

#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "ast/diagnostics.h"
#include "lower/compile.h"
#include "trace/ir.h"

namespace povc::lower::test {

struct Run {
  Diagnostics diags;
  std::optional<ir::Scene> scene;
  std::string debug;  // what the scene's #debug wrote

  size_t errors() const { return diags.error_count(); }
  size_t warnings() const { return diags.warning_count(); }
  // The diagnostics' messages with line:col (and the file's name when it is not the scene's),
  // one per line, in the order reported.
  std::string listing() const {
    std::string out;
    for (const Diagnostic& d : diags.all()) {
      if (d.located) {
        const SourceFile& f = diags.file(d.range.file);
        const LineCol lc = f.locate(d.range.begin);
        if (f.path() != "test.pov") out += f.path() + ":";
        out += std::to_string(lc.line) + ":" + std::to_string(lc.col) + ": ";
      }
      out += (d.severity == Severity::Error ? "error: " : "warning: ") + d.message + "\n";
    }
    return out;
  }
  // Every diagnostic as povc prints it: position, message, source excerpt, help and notes.
  std::string full_listing() const {
    std::string out;
    for (const Diagnostic& d : diags.all()) out += diags.format(d);
    return out;
  }
  const Diagnostic* find(const std::string& message) const {
    for (const Diagnostic& d : diags.all()) {
      if (d.message == message) return &d;
    }
    return nullptr;
  }
  // The line of the scene at `r`'s beginning.
  unsigned line_of(SourceRange r) const { return diags.file(r.file).locate(r.begin).line; }
  const ir::Object& object(size_t k) const { return scene->objects.at(k); }
};

// Compiles `text` as the scene "test.pov", without the standard include files; #debug output is
// kept in Run::debug.
inline std::unique_ptr<Run> run(const std::string& text, lower::CompileOptions options = {}) {
  auto r = std::make_unique<Run>();
  options.standard_includes = false;
  std::ostringstream debug;
  if (!options.debug_stream) options.debug_stream = &debug;
  r->scene = lower::compile_text("test.pov", text, options, r->diags).scene;
  r->debug = debug.str();
  return r;
}

inline void check_vec(const ir::Vec3& v, double x, double y, double z) {
  CHECK(v.x == doctest::Approx(x));
  CHECK(v.y == doctest::Approx(y));
  CHECK(v.z == doctest::Approx(z));
}

inline ir::Vec3 to_world(const ir::Object& o, ir::Vec3 p) {
  return ir::Vec3(o.transform->to_world * glm::dvec4(p, 1.0));
}

// Object k's whole surface: its own pigment with its shared finish.
inline ir::Material material_of(const ir::Scene& s, uint32_t k) {
  const ir::Object& o = s.objects.at(k);
  return {o.pigment, ir::finish_of(s, o)};
}

}  // namespace povc::lower::test
