// The povc command: options, then the stages in order (parse, lower, render, write), then an
// exit status. No rendering logic lives here.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <span>
#include <thread>

#include "ast/printer.h"
#include "grammar/lexer.h"
#include "grammar/parser.h"
#include "lower/compile.h"
#include "trace/camera.h"
#include "trace/image_file.h"
#include "trace/parallel.h"
#include "trace/render.h"

namespace {

enum Exit { kOk = 0, kSceneError = 1, kUsageError = 2, kIoError = 3, kSystemError = 4 };

struct Args {
  std::string scene;
  std::string output;
  bool render = false;
  bool dump_ast = false;
  bool dump_ir = false;
  bool dump_expanded = false;
  bool check = false;
  bool json = false;
  int width = 512;
  int height = 512;
  std::optional<int> max_depth;
  std::optional<double> min_weight;
  int threads = 0;
  bool bind_threads = false;
  std::string compat = "assignment";
  int bit_depth = 8;
  bool stats = false;
  bool quiet = false;
  bool werror = false;
  std::vector<std::string> library_paths;
  std::vector<std::string> allow_io;
  bool no_expression_cache = false;
  std::optional<double> antialias;  // the threshold; none: off
  int aa_depth = 3;
  double aa_gamma = 2.5;
};

// ---- POV-Ray's switches ---------------------------------------------------------------------
//
// `+W800 +H600 +A0.3 -J +Iscene.pov` beside povc's own options: each switch is taken out of the
// command line before CLI11 sees the rest, and applied after povc's options (so it wins). Letters
// are case-insensitive after a '+'; after a '-' only POV-Ray's upper-case forms are switches,
// since povc's own short options are '-' and a letter too.
struct PovSwitches {
  std::optional<std::string> input, output;
  std::optional<int> width, height, threads, aa_depth, bit_depth;
  std::optional<double> aa_gamma;
  std::optional<bool> antialias;
  std::optional<double> aa_threshold;
  std::optional<double> aa_threshold_only;  // INI's Antialias_Threshold: sets it, turns nothing on
  std::vector<std::string> library_paths;
  std::vector<std::string> warnings;
};

bool parse_number(std::string_view text, double& out) {
  if (text.empty()) return false;
  const std::string s(text);
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t k = 0; k < prefix.size(); ++k)
    if (std::toupper(static_cast<unsigned char>(s[k])) != prefix[k]) return false;
  return true;
}

// Whether `arg` is written as a POV-Ray switch: any '+' word, or a '-' and one of POV-Ray's
// upper-case switch letters that povc's own options do not use.
bool is_pov_switch(std::string_view arg) {
  if (arg.size() < 2) return false;
  if (arg[0] == '+') return true;
  if (arg[0] != '-' || arg[1] == '-') return false;
  for (std::string_view p : {"D", "A", "J", "WT", "Q", "I", "O", "R", "V", "P", "X", "F", "G"})
    if (arg.substr(1, p.size()) == p) return true;
  return false;
}

constexpr const char* kPovSwitchList =
    "+I +O +W +H +A[n] -A +AM1 +AG +R +J -J +WT +Q +L +D -D +F +V +P +X +G";

// Applies one switch; an error message for a bad or unknown one.
std::string apply_pov_switch(std::string_view arg, PovSwitches& sw) {
  const bool on = arg[0] == '+';
  const std::string_view body = arg.substr(1);
  auto integer = [&](std::string_view text, int lo, int hi, std::optional<int>& slot) -> std::string {
    double v = 0;
    if (!parse_number(text, v) || v != std::floor(v) || v < lo || v > hi)
      return fmt::format("'{}' needs a whole number from {} to {}", arg, lo, hi);
    slot = static_cast<int>(v);
    return {};
  };
  if (starts_with_ci(body, "WT")) return integer(body.substr(2), 1, 1024, sw.threads);
  if (starts_with_ci(body, "AM")) {
    double m = 0;
    if (!parse_number(body.substr(2), m) || (m != 1 && m != 2 && m != 3))
      return fmt::format("'{}': the sampling method is 1, 2 or 3", arg);
    if (m != 1)
      sw.warnings.push_back(fmt::format("antialiasing method {} is not built yet: method 1 is used", m));
    return {};
  }
  if (starts_with_ci(body, "AG")) {
    double g = 0;
    if (!parse_number(body.substr(2), g) || !(g > 0)) return fmt::format("'{}' needs a gamma above 0", arg);
    sw.aa_gamma = g;
    return {};
  }
  const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(body[0])));
  const std::string_view rest = body.substr(1);
  switch (letter) {
    case 'I':
      if (rest.empty()) return fmt::format("'{}' needs a file name: +Iscene.pov", arg);
      sw.input = std::string(rest);
      return {};
    case 'O':
      if (rest.empty()) return fmt::format("'{}' needs a file name: +Oimage.png", arg);
      sw.output = std::string(rest);
      return {};
    case 'W': return integer(rest, 1, 65535, sw.width);
    case 'H':
      if (starts_with_ci(rest, "R") && rest.size() == 1) return {};  // +HR: high reproducibility, always so
      return integer(rest, 1, 65535, sw.height);
    case 'A': {
      sw.antialias = on;
      if (!rest.empty()) {
        double t = 0;
        if (!parse_number(rest, t) || t < 0)
          return fmt::format("'{}': the threshold is a number from 0 up", arg);
        sw.aa_threshold = t;
      }
      return {};
    }
    case 'R': return integer(rest, 1, 9, sw.aa_depth);
    case 'J':
      if (on) sw.warnings.push_back("povc does not jitter antialiasing samples: it renders as with -J");
      return {};
    case 'Q':
      sw.warnings.push_back(fmt::format("'{}' is ignored: povc renders at full quality", arg));
      return {};
    case 'L':
      if (rest.empty()) return fmt::format("'{}' needs a folder: +L/usr/share/povray-3.7/include", arg);
      sw.library_paths.emplace_back(rest);
      return {};
    case 'D':
      if (on && rest.empty()) sw.warnings.push_back("povc has no display window: +D is ignored");
      return {};
    case 'F': {
      if (rest.empty()) return {};
      const char type = static_cast<char>(std::toupper(static_cast<unsigned char>(rest[0])));
      if (type != 'N')
        return fmt::format("'{}': povc writes PNG (+FN, +FN16) or, for an output name ending in .ppm, PPM",
                           arg);
      if (rest.size() > 1) {
        double bits = 0;
        if (!parse_number(rest.substr(1), bits) || (bits != 8 && bits != 16))
          return fmt::format("'{}': a PNG has 8 or 16 bits per channel", arg);
        sw.bit_depth = static_cast<int>(bits);
      }
      return {};
    }
    case 'V':
    case 'P':
    case 'X':
    case 'G': return {};  // verbose, pause, abort, text streams
    default: break;
  }
  return fmt::format("unknown POV-Ray switch '{}'; povc reads {}", arg, kPovSwitchList);
}

bool is_ini_name(std::string_view name) {
  return name.size() > 4 && starts_with_ci(name.substr(name.size() - 4), ".INI");
}

std::string read_ini(const std::string& path, PovSwitches& sw, int depth);

// Applies a switch, or reads the INI file that +I names.
std::string apply_switch_or_ini(std::string_view arg, PovSwitches& sw, int depth) {
  if (arg.size() > 2 && std::toupper(static_cast<unsigned char>(arg[1])) == 'I' && is_ini_name(arg.substr(2)))
    return read_ini(std::string(arg.substr(2)), sw, depth + 1);
  return apply_pov_switch(arg, sw);
}

// A POV-Ray INI file: `Key=Value` lines (keys in any case), switches, `;` comments. Lines in a
// [section] are passed over (POV-Ray reads them only when `name.ini[section]` asks).
std::string read_ini(const std::string& path, PovSwitches& sw, int depth) {
  if (depth > 8) return fmt::format("{}: INI files nest more than 8 deep", path);
  std::ifstream in(path);
  if (!in) return fmt::format("cannot open the INI file '{}'", path);
  std::string line;
  bool in_section = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const size_t semi = line.find(';'); semi != std::string::npos) line.erase(semi);
    auto trim = [](std::string t) {
      const size_t b = t.find_first_not_of(" \t\r");
      if (b == std::string::npos) return std::string();
      return t.substr(b, t.find_last_not_of(" \t\r") - b + 1);
    };
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = fmt::format("{}:{}", path, number);
    if (line[0] == '[') {
      in_section = true;
      continue;
    }
    if (in_section) continue;
    if (line[0] == '+' || line[0] == '-') {
      if (std::string e = apply_switch_or_ini(line, sw, depth); !e.empty()) return where + ": " + e;
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos) {
      sw.warnings.push_back(fmt::format("{}: '{}' is not 'Key=Value': left out", where, line));
      continue;
    }
    std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    for (char& c : key) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string v = value;
    for (char& c : v) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const bool yes = v == "ON" || v == "TRUE" || v == "YES" || v == "1";
    const bool no = v == "OFF" || v == "FALSE" || v == "NO" || v == "0";
    auto boolean = [&](char letter) -> std::string {
      if (!yes && !no) return fmt::format("{} needs on or off, not '{}'", trim(line.substr(0, eq)), value);
      return apply_pov_switch(std::string(1, yes ? '+' : '-') + letter, sw);
    };
    std::string e;
    if (key == "INPUT_FILE_NAME")
      e = apply_switch_or_ini("+I" + value, sw, depth);
    else if (key == "OUTPUT_FILE_NAME")
      e = apply_pov_switch("+O" + value, sw);
    else if (key == "WIDTH")
      e = apply_pov_switch("+W" + value, sw);
    else if (key == "HEIGHT")
      e = apply_pov_switch("+H" + value, sw);
    else if (key == "ANTIALIAS")
      e = boolean('A');
    else if (key == "ANTIALIAS_THRESHOLD") {
      double t = 0;
      if (!parse_number(value, t) || t < 0)
        e = "Antialias_Threshold is a number from 0 up";
      else
        sw.aa_threshold_only = t;
    } else if (key == "ANTIALIAS_DEPTH")
      e = apply_pov_switch("+R" + value, sw);
    else if (key == "ANTIALIAS_GAMMA")
      e = apply_pov_switch("+AG" + value, sw);
    else if (key == "SAMPLING_METHOD")
      e = apply_pov_switch("+AM" + value, sw);
    else if (key == "JITTER")
      e = boolean('J');
    else if (key == "LIBRARY_PATH")
      e = apply_pov_switch("+L" + value, sw);
    else if (key == "WORK_THREADS")
      e = apply_pov_switch("+WT" + value, sw);
    else if (key == "QUALITY")
      e = apply_pov_switch("+Q" + value, sw);
    else if (key == "BITS_PER_COLOR" || key == "BITS_PER_COLOUR")
      e = apply_pov_switch("+FN" + value, sw);
    else if (key == "OUTPUT_FILE_TYPE")
      e = apply_pov_switch("+F" + value, sw);
    else if (key == "DISPLAY" || key == "VERBOSE" || key == "PAUSE_WHEN_DONE") {
    } else
      sw.warnings.push_back(
          fmt::format("{}: povc does not read the INI key '{}': left out", where, line.substr(0, eq)));
    if (!e.empty()) return e.starts_with(path) ? e : where + ": " + e;
  }
  return {};
}

// Takes the POV-Ray switches (and INI files: a scene name ending in .ini, or +Iname.ini) out of
// argv: the rest, for CLI11, in `rest`.
std::string take_pov_switches(int argc, char** argv, PovSwitches& sw, std::vector<std::string>& rest) {
  rest.emplace_back(argv[0]);
  bool options_ended = false;
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k];
    if (arg == "--") options_ended = true;
    if (!options_ended && is_pov_switch(arg)) {
      if (std::string e = apply_switch_or_ini(arg, sw, 0); !e.empty()) return e;
      continue;
    }
    if (!options_ended && arg[0] != '-' && is_ini_name(arg)) {
      if (std::string e = read_ini(std::string(arg), sw, 1); !e.empty()) return e;
      continue;
    }
    rest.emplace_back(arg);
  }
  return {};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The default output: the scene's name with .png, in the current folder (stdin.png for the
// standard input).
std::string default_output(const std::string& scene) {
  if (scene == "-") return "stdin.png";
  return std::filesystem::path(scene).filename().replace_extension(".png").string();
}

// write_s: writing the image after rendering ended; encode_s: all the writing, most of it
// overlapping the render.
void print_stats(const povc::trace::RenderStats& s, double parse_s, double lower_s, double write_s,
                 double encode_s, int width, int height, int threads, bool bound) {
  const uint64_t rays = s.camera_rays + s.reflected_rays + s.refracted_rays + s.shadow_rays;
  const double per_ray = rays ? 1.0 / static_cast<double>(rays) : 0.0;
  std::cerr << fmt::format(
      "povc stats: {}x{}, {} thread{}{}\n"
      "  parse   {:8.3f} s\n  lower   {:8.3f} s\n  build   {:8.3f} s\n  render  {:8.3f} s\n  write   {:8.3f} "
      "s after rendering ({:.3f} s in all, overlapping it)\n"
      "  rays: camera {}, reflected {}, refracted {}, shadow {} (total {}, {:.2f} M/s)\n"
      "  per ray: {:.2f} box tests, {:.2f} object tests\n",
      width, height, threads, threads == 1 ? "" : "s", bound ? ", bound to cores" : "", parse_s, lower_s,
      s.build_seconds, s.render_seconds, write_s, encode_s, s.camera_rays, s.reflected_rays, s.refracted_rays,
      s.shadow_rays, rays, s.render_seconds > 0 ? rays / s.render_seconds / 1e6 : 0.0,
      static_cast<double>(s.box_tests) * per_ray, static_cast<double>(s.object_tests) * per_ray);
}

// ---- signals --------------------------------------------------------------------------------
//
// SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGXCPU end povc with one line on stderr and no
// temporary image left behind, then by the signal itself (SIGQUIT and SIGXCPU: by exit status
// 128 + the signal, without a core dump of a run that ended cleanly), so that a shell sees
// status 128 + the signal (130 for Ctrl-C) and a script's loop stops. During the render the
// first signal stops it: its tiles wind down in moments, and --stats still reports what was
// traced. Any other time, or at a second signal, the handler ends the process at once. A crash
// (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) also removes the temporary image before it ends
// the process as it would have ended.

// SIGXCPU too: past a CPU-time limit (ulimit -t) povc ends as if told to stop.
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGXCPU};
constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

std::atomic<bool> rendering{false};         // the render is under way: a first signal stops it
std::atomic<bool> stop_render{false};       // RenderOptions::stop
std::atomic<int> stopped_by{0};             // the signal that stopped the render
std::atomic<bool> progress_on_line{false};  // the progress line may be on the screen
std::atomic<bool> makes_image{false};       // the run is to write an image (not --check or a dump)
struct sigaction crash_defaults[std::size(kCrashSignals)];

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
    case SIGXCPU: return "SIGXCPU";
    default: return "a signal";
  }
}

// Only async-signal-safe calls from here: write, unlink (remove_temporary_images), sigaction,
// raise, _exit.
void write_text(const char* text) {
  for (size_t left = std::strlen(text); left > 0;) {
    const ssize_t n = write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<size_t>(n);
  }
}

// Ends the process as `sig` would, once the temporary image is gone.
[[noreturn]] void end_by_signal(int sig) {
  povc::trace::remove_temporary_images();
  if (sig != SIGQUIT && sig != SIGXCPU) {  // their default action would dump core
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    sigset_t just;
    sigemptyset(&just);
    sigaddset(&just, sig);
    pthread_sigmask(SIG_UNBLOCK, &just, nullptr);
    raise(sig);
  }
  _exit(128 + sig);
}

void on_stop_signal(int sig) {
  if (rendering.load() && !stop_render.exchange(true)) {
    stopped_by.store(sig);
    return;  // the render winds down; run() reports it and ends the process
  }
  if (progress_on_line.load()) write_text("\n");
  write_text("povc: interrupted by ");
  write_text(signal_name(sig));
  write_text(makes_image.load() ? ": no image written\n" : "\n");
  end_by_signal(sig);
}

void on_crash_signal(int sig, siginfo_t* info, void*) {
  povc::trace::remove_temporary_images();
  // The action povc replaced (the default, or a sanitizer's report) takes over: put back, it
  // meets the faulting instruction again on return; a signal sent by kill() is raised again.
  for (size_t k = 0; k < std::size(kCrashSignals); ++k)
    if (kCrashSignals[k] == sig) sigaction(sig, &crash_defaults[k], nullptr);
  if (info->si_code <= 0) raise(sig);
}

void install_signal_handlers() {
  struct sigaction stop {};
  stop.sa_handler = on_stop_signal;
  sigemptyset(&stop.sa_mask);
  for (int sig : kStopSignals) sigaddset(&stop.sa_mask, sig);
  // A signal ignored on entry stays ignored: nohup's SIGHUP, and SIGINT and SIGQUIT for a
  // command a shell started in the background.
  for (int sig : kStopSignals) {
    struct sigaction before {};
    if (sigaction(sig, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
    sigaction(sig, &stop, nullptr);
  }
  // A stack overflow's SIGSEGV needs a stack to run its handler on (this thread's only).
  static char crash_stack[64 * 1024];
  stack_t alternate{};
  alternate.ss_sp = crash_stack;
  alternate.ss_size = sizeof crash_stack;
  sigaltstack(&alternate, nullptr);
  struct sigaction crash {};
  crash.sa_sigaction = on_crash_signal;
  crash.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&crash.sa_mask);
  for (size_t k = 0; k < std::size(kCrashSignals); ++k)
    sigaction(kCrashSignals[k], &crash, &crash_defaults[k]);
  // Past a file-size limit (ulimit -f) a write then fails with "File too large", reported with
  // the file's name, instead of the signal killing povc with the temporary image half written.
  signal(SIGXFSZ, SIG_IGN);
}

// What the front end hands on: the IR, and the times of its stages.
struct FrontEnd {
  std::optional<povc::ir::Scene> ir;
  double parse_seconds = 0;
  double lower_seconds = 0;  // lowering overlaps parsing: this is the time spent lowering
  uint64_t expressions_replayed = 0;
  std::vector<std::string> inputs;  // every file the scene read: the image must replace none
};

constexpr int kContinue = -1;  // read_scene(): the scene is ready to render

// Prints the diagnostics; --quiet leaves out a run's warnings when it has no error.
void report(const Args& a, const povc::Diagnostics& diags) {
  if (a.quiet && !diags.has_errors()) return;
  diags.print(std::cerr);
}

// --dump-ast: the scene file's syntax tree, as the grammar builds it.
int dump_ast(const Args& a) {
  povc::Diagnostics diags;
  diags.set_werror(a.werror);
  auto file = povc::grammar::read_source(a.scene, diags);
  if (!file) {
    report(a, diags);
    return kIoError;
  }
  const uint32_t id = diags.add_file(file);
  auto tokens = povc::grammar::lex_file(file, id, diags);
  report(a, diags);
  if (!tokens) return kSceneError;
  std::cout << (a.json ? povc::ast::print_json(*tokens) : povc::ast::print_text(*tokens));
  return diags.has_errors() ? kSceneError : kOk;
}

// Reads and compiles the scene and reports its diagnostics; --check and --dump-ir end here.
// `workers` are the threads that lex a large scene ahead of the reader, and later build and
// render.
int read_scene(const Args& a, FrontEnd& front, std::optional<povc::trace::Workers>& workers) {
  povc::Diagnostics diags;
  diags.set_werror(a.werror);
  workers.emplace(a.threads, a.bind_threads ? povc::trace::Binding::Cores : povc::trace::Binding::None);
  povc::lower::CompileOptions options;
  options.compat = a.compat == "povray37" ? povc::ir::Compat::Povray37 : povc::ir::Compat::Assignment;
  options.max_depth = a.max_depth;
  options.min_weight = a.min_weight;
  for (const auto& p : a.library_paths) options.library_paths.emplace_back(p);
  for (const auto& p : a.allow_io) options.allow_io.emplace_back(p);
  const std::string out = a.output.empty() ? default_output(a.scene) : a.output;
  options.output_folder = std::filesystem::path(out).parent_path();
  if (options.output_folder.empty()) options.output_folder = ".";
  options.image_width = a.width;
  options.expression_cache = !a.no_expression_cache;
  options.image_height = a.height;
  options.threads = static_cast<unsigned>(workers->size());
  options.run_on_threads = std::bind_front(&povc::trace::Workers::run, &*workers);
  povc::lower::CompileResult result = povc::lower::compile(a.scene, options, diags);
  front.ir = std::move(result.scene);
  front.parse_seconds = result.read_seconds;
  front.lower_seconds = result.interpret_seconds;
  front.expressions_replayed = result.expressions_replayed;
  for (const auto& p : result.inputs) front.inputs.push_back(p.string());
  report(a, diags);
  if (result.unreadable) return kIoError;
  if (!front.ir || diags.has_errors()) return kSceneError;
  if (const std::string problem = povc::trace::camera_problem(front.ir->camera); !problem.empty()) {
    std::cerr << "povc: error: " << problem << "\n";
    return kSceneError;
  }
  if (a.check) {
    if (a.stats) {
      std::cerr << fmt::format("povc stats: parse {:.3f} s, lower {:.3f} s, {} expressions replayed\n",
                               front.parse_seconds, front.lower_seconds, front.expressions_replayed);
    }
    return kOk;
  }
  if (a.dump_ir) {
    std::cout << povc::ir::dump(*front.ir);
    return kOk;
  }
  if (a.dump_expanded) {
    std::cout << povc::ir::print_sdl(*front.ir, a.scene);
    return kOk;
  }
  return kContinue;
}

// Everything after the command line: the chosen stage, or all of them.
int run(const Args& a);

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"povc: a compiler-style renderer for the POV-Ray scene language", "povc"};
  app.add_option("scene", a.scene, "The scene file (.pov) to read; - reads it from the standard input");
  auto* render_flag = app.add_flag("--render", a.render, "Render the scene to an image (the default action)");
  auto* ast_flag = app.add_flag("--dump-ast", a.dump_ast, "Print the scene as parsed (the AST) and exit");
  auto* ir_flag = app.add_flag("--dump-ir", a.dump_ir, "Print the resolved render IR and exit");
  auto* expanded_flag = app.add_flag(
      "--dump-expanded", a.dump_expanded,
      "Print the scene after its includes, macros, loops and conditions as plain SDL (values for names) and exit");
  auto* check_flag = app.add_flag(
      "--check", a.check, "Read and resolve the scene, report its errors and warnings, render nothing");
  render_flag->excludes(ast_flag)->excludes(ir_flag)->excludes(check_flag)->excludes(expanded_flag);
  ast_flag->excludes(ir_flag)->excludes(check_flag)->excludes(expanded_flag);
  ir_flag->excludes(check_flag)->excludes(expanded_flag);
  check_flag->excludes(expanded_flag);
  app.add_flag("--json", a.json, "With --dump-ast: print JSON instead of the indented tree")->needs(ast_flag);
  app.add_option(
      "-o,--output", a.output,
      "Output image (.png, or .ppm); default: SCENE's name with .png here (stdin.png for -). It "
      "replaces a regular file only, never the scene itself; a symbolic link is written through to "
      "the file it names");
  app.add_option("-W,--width", a.width, "Image width in pixels")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  app.add_option("-H,--height", a.height, "Image height in pixels")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  app.add_option(
         "-d,--max-depth", a.max_depth,
         "Maximal recursion depth: 1 traces camera rays only (default: the scene's max_trace_level, at "
         "most 256, or 5)")
      ->check(CLI::Range(1, 256));
  app.add_option("-w,--min-weight", a.min_weight,
                 "Ray weight threshold in [0, 1]: rays of lower weight are not traced (default: the scene's "
                 "adc_bailout, or 1/255)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("-t,--threads", a.threads,
                 "Threads to parse, build and render with (default: one per core the process may use); fewer "
                 "start where the system has no more, or an address-space limit (ulimit -v) no room for their "
                 "stacks")
      ->check(CLI::Range(0, 1024));
  app.add_flag("--bind-threads", a.bind_threads,
               "Pin each thread to a core of the process's affinity mask (for a process that has those cores "
               "to itself)");
  app.add_option(
         "--compat", a.compat,
         "Rule set: 'assignment' (the assignment's lighting formula) or 'povray37' (POV-Ray 3.7's rules)")
      ->check(CLI::IsMember({"assignment", "povray37"}))
      ->capture_default_str();
  app.add_option("--bit-depth", a.bit_depth, "Bits per channel of the PNG: 8 or 16")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  app.add_option("-L,--library-path", a.library_paths,
                 "A folder #include searches (after the scene's folder and the current one); repeatable")
      ->type_name("DIR");
  app.add_option("--allow-io", a.allow_io,
                 "A further folder the scene's #fopen may read and write (it may read its own folder and the "
                 "library paths, and write beside the output image); repeatable")
      ->type_name("DIR");
  app.add_option("--antialias", a.antialias,
                 "Supersample a pixel that differs from its left or upper one by this much (POV-Ray's +A, "
                 "method 1; POV-Ray's usual threshold is 0.3); default off")
      ->check(CLI::Range(0.0, 3.0))
      ->type_name("THRESHOLD");
  app.add_option("--aa-depth", a.aa_depth,
                 "With --antialias: an N x N grid of samples per pixel (POV-Ray's +R)")
      ->check(CLI::Range(1, 9))
      ->capture_default_str();
  app.add_flag("--stats", a.stats, "Print times, ray counts and tests per ray on stderr");
  app.add_flag("-q,--quiet", a.quiet, "No progress line and no warnings");
  app.add_flag("--werror", a.werror, "Treat warnings as errors");
  // For the tests, which compare the scenes' results with and without it: not in --help.
  app.add_flag("--no-expression-cache", a.no_expression_cache)->group("");
  app.footer(
      "Exit status: 0 success, 1 error in the scene, 2 bad command line, 3 input/output error, 4 out of\n"
      "memory (or another failure of the system). SIGINT, SIGTERM, SIGHUP, SIGQUIT, or SIGXCPU past a\n"
      "soft CPU-time limit, ends povc with one line and no image or temporary file left, by that\n"
      "signal: status 128 + its number (130 for Ctrl-C). During the render a first signal stops it in\n"
      "moments (--stats still reports), a second ends povc at once.\n"
      "POV-Ray's switches are read too: +Iscene.pov +Oimage.png +W +H +A[threshold] -A +AM1 +AG +R +J -J\n"
      "+WT +Q +L<dir> +D -D +FN[16] (POV-Ray's meaning; +J and +Q are ignored with a warning), and INI\n"
      "files (povc scene.ini, or +Iscene.ini): Input_File_Name, Output_File_Name, Width, Height,\n"
      "Antialias, Antialias_Threshold, Antialias_Depth, Jitter, Library_Path; other keys warn.\n"
      "Example: povc --render scenes/assignment.pov -o assignment.png --max-depth 5 --min-weight 0.004");

  PovSwitches sw;
  std::vector<std::string> rest;
  if (std::string e = take_pov_switches(argc, argv, sw, rest); !e.empty()) {
    std::cerr << "povc: error: " << e << "\n       run 'povc --help' for the options\n";
    return kUsageError;
  }
  try {
    std::vector<char*> args;
    for (std::string& r : rest) args.push_back(r.data());
    app.parse(static_cast<int>(args.size()), args.data());
    // POV-Ray's switches, over povc's own options.
    if (sw.input) {
      if (!a.scene.empty() && a.scene != *sw.input)
        throw CLI::ValidationError("scene", fmt::format("two scenes given: {} and +I{}", a.scene, *sw.input));
      a.scene = *sw.input;
    }
    if (a.scene.empty()) throw CLI::RequiredError("scene (or +Iscene.pov)");
    if (sw.output) a.output = *sw.output;
    if (sw.width) a.width = *sw.width;
    if (sw.height) a.height = *sw.height;
    if (sw.threads) a.threads = *sw.threads;
    if (sw.aa_depth) a.aa_depth = *sw.aa_depth;
    if (sw.aa_gamma) a.aa_gamma = *sw.aa_gamma;
    if (sw.bit_depth) a.bit_depth = *sw.bit_depth;
    for (const auto& p : sw.library_paths) a.library_paths.push_back(p);
    if (sw.aa_threshold_only && !sw.aa_threshold) sw.aa_threshold = sw.aa_threshold_only;
    if (sw.antialias) {
      if (*sw.antialias)
        a.antialias = sw.aa_threshold.value_or(a.antialias.value_or(0.3));
      else
        a.antialias.reset();
    } else if (sw.aa_threshold && !sw.aa_threshold_only) {
      a.antialias = *sw.aa_threshold;
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "povc: error: " << e.what() << "\n       run 'povc --help' for the options\n";
    return kUsageError;
  }
  if (!a.quiet)
    for (const std::string& w : sw.warnings) std::cerr << "povc: warning: " << w << "\n";
  if (a.werror && !sw.warnings.empty()) {
    std::cerr << "povc: error: warnings are errors (--werror)\n";
    return kUsageError;
  }

  install_signal_handlers();
  // Out of memory, or no thread to be had where one is needed: a message and a status, not a
  // crash. Nothing is left half written (ImageWriter renames its file only when finished).
  try {
    return run(a);
  } catch (const std::bad_alloc&) {
    std::cerr << "povc: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "povc: error: " << e.what() << "\n";
  }
  return kSystemError;
}

namespace {

int run(const Args& a) {
  makes_image = !a.dump_ast && !a.dump_ir && !a.check;
  if (a.dump_ast) return dump_ast(a);
  // Freed on the way out like everything else: taking the IR apart costs well under 1% of a run.
  FrontEnd front;
  std::optional<povc::trace::Workers> workers;
  if (const int status = read_scene(a, front, workers); status != kContinue) return status;
  const double parse_s = front.parse_seconds;
  const double lower_s = front.lower_seconds;
  const povc::ir::Scene& ir = *front.ir;

  // The output file is opened before rendering: a target that cannot be written is reported
  // at once, and the image is encoded band by band while the rest of it renders.
  const std::string out = a.output.empty() ? default_output(a.scene) : a.output;
  // Every file the scene was read from (itself, its includes, what it #read), which the image
  // must not replace.
  const std::vector<std::string>& inputs = front.inputs;
  std::string error;
  auto writer = povc::trace::ImageWriter::open(out, a.width, a.height, a.bit_depth, error, inputs);
  if (!writer) {
    std::cerr << "povc: error: " << error << "\n";
    return kIoError;
  }
  writer->set_gamma(ir.settings.output_gamma);
  double encode_s = 0;
  povc::trace::RenderOptions render_options;
  render_options.width = a.width;
  render_options.height = a.height;
  render_options.progress = !a.quiet && isatty(STDERR_FILENO);
  render_options.stop = &stop_render;
  render_options.antialias = a.antialias.value_or(-1.0);
  render_options.aa_depth = a.aa_depth;
  render_options.aa_gamma = a.aa_gamma;
  if (!a.quiet) {
    render_options.warn = [](const std::string& message) {
      std::cerr << "povc: warning: " << message
                << "\n      = help: a lower --max-depth or a higher --min-weight cuts the ray tree short\n";
    };
  }
  povc::trace::RenderStats stats;
  progress_on_line = render_options.progress;
  rendering = true;
  // The image goes to the writer band by band; it is never held whole.
  const bool complete = povc::trace::render_rows(
      ir, render_options, *workers,
      [&](const povc::trace::Rows& rows) {
        const auto t = std::chrono::steady_clock::now();
        writer->write_rows(rows);  // an error sticks and is reported by finish()
        encode_s += seconds_since(t);
      },
      &stats);
  rendering = false;
  progress_on_line = false;
  if (!complete) {
    writer.reset();  // removes the temporary image
    const int sig = stopped_by.load();
    std::cerr << fmt::format("povc: interrupted by {} after {:.1f} s of rendering: no image written\n",
                             signal_name(sig), stats.render_seconds);
    if (a.stats) print_stats(stats, parse_s, lower_s, 0, encode_s, a.width, a.height, workers->size(),
                             a.bind_threads);
    std::cerr.flush();
    end_by_signal(sig);
  }
  const auto t_finish = std::chrono::steady_clock::now();
  error = writer->finish();
  const double write_s = seconds_since(t_finish);
  encode_s += write_s;
  if (!error.empty()) {
    std::cerr << "povc: error: " << error << "\n";
    return kIoError;
  }
  if (a.stats)
    print_stats(stats, parse_s, lower_s, write_s, encode_s, a.width, a.height, workers->size(),
                a.bind_threads);
  return kOk;
}

}  // namespace
