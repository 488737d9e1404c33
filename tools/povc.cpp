// The povc command: options, then the stages in order (parse, lower, render, write), then an
// exit status. No rendering logic lives here.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <span>
#include <thread>

#include "ast/printer.h"
#include "grammar/parser.h"
#include "lower/lower.h"
#include "trace/image_file.h"
#include "trace/parallel.h"
#include "trace/render.h"

namespace {

#ifdef POVC_FREE_AT_EXIT
constexpr bool kFreeAtExit = true;
#else
constexpr bool kFreeAtExit = false;
#endif

enum Exit { kOk = 0, kSceneError = 1, kUsageError = 2, kIoError = 3, kSystemError = 4 };

struct Args {
  std::string scene;
  std::string output;
  bool render = false;
  bool dump_ast = false;
  bool dump_ir = false;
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
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The default output: the scene's name with .png, in the current folder.
std::string default_output(const std::string& scene) {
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

// What the front end hands on: the IR, and the times of its stages.
struct FrontEnd {
  std::optional<povc::ir::Scene> ir;
  double parse_seconds = 0;
  double lower_seconds = 0;  // lowering overlaps parsing: this is the time spent lowering
};

constexpr int kContinue = -1;  // read_scene(): the scene is ready to render

// Prints the diagnostics; --quiet leaves out a run's warnings when it has no error.
void report(const Args& a, const povc::Diagnostics& diags) {
  if (a.quiet && !diags.has_errors()) return;
  diags.print(std::cerr);
}

// --dump-ast: the whole scene parsed into one AST, printed.
int dump_ast(const Args& a) {
  povc::Diagnostics diags;
  diags.set_werror(a.werror);
  auto file = povc::grammar::read_source(a.scene, diags);
  if (!file) {
    report(a, diags);
    return kIoError;
  }
  auto parsed =
      povc::grammar::parse(file, diags, static_cast<unsigned>(povc::trace::thread_count(a.threads)));
  report(a, diags);
  if (!parsed) return kSceneError;
  std::cout << (a.json ? povc::ast::print_json(*parsed, *file) : povc::ast::print_text(*parsed, *file));
  // Taking a large AST apart node by node costs a tenth of the run, so it is left to the exit
  // (moved out of `parsed` and leaked on purpose), unless this build is for the sanitizers,
  // whose leak check must see every block freed.
  if (!kFreeAtExit) new povc::ast::Scene(std::move(*parsed));
  return diags.has_errors() ? kSceneError : kOk;
}

// Reads, parses and lowers the scene and reports its diagnostics; --check and --dump-ir end
// here. The scene is lowered run by run as it is parsed, each run's AST freed once lowered:
// memory holds a few runs' AST, never the whole scene's, and lowering overlaps parsing. The
// source text and the diagnostics go when this returns: the renderer needs neither. `workers`
// gets the threads that parse here and later build and render (bound one to a core on request).
int read_scene(const Args& a, FrontEnd& front, std::optional<povc::trace::Workers>& workers) {
  povc::Diagnostics diags;
  diags.set_werror(a.werror);
  const auto t_parse = std::chrono::steady_clock::now();
  auto file =
      povc::grammar::read_source(a.scene, diags, static_cast<unsigned>(povc::trace::thread_count(a.threads)));
  if (!file) {
    report(a, diags);
    return kIoError;
  }
  povc::lower::Options lower_options;
  lower_options.compat = a.compat == "povray37" ? povc::ir::Compat::Povray37 : povc::ir::Compat::Assignment;
  lower_options.max_depth = a.max_depth;
  lower_options.min_weight = a.min_weight;
  povc::lower::Lowerer lowerer(lower_options, diags);
  // Sizes the IR's arrays before the objects are counted: an object statement takes more than
  // 64 bytes of text in any scene worth streaming (more objects only cost the arrays a move).
  lowerer.begin(file->text().size() / 64 + 16);
  // After the threads that begin() and read_source() may start, which would inherit the calling
  // thread's one core if it were bound by then.
  workers.emplace(a.threads, a.bind_threads ? povc::trace::Binding::Cores : povc::trace::Binding::None);
  double lower_s = 0;
  povc::grammar::StreamOptions stream_options;
  stream_options.threads = static_cast<unsigned>(workers->size());
  stream_options.run_on_threads = std::bind_front(&povc::trace::Workers::run, &*workers);
  const bool parsed = povc::grammar::parse_streamed(
      file, diags,
      [&](std::span<const povc::ast::Statement> run) {
        const auto t = std::chrono::steady_clock::now();
        lowerer.add(run);
        lower_s += seconds_since(t);
      },
      stream_options);
  if (!parsed) {
    report(a, diags);
    return kSceneError;
  }
  const auto t_finish = std::chrono::steady_clock::now();
  front.ir = lowerer.finish();
  front.lower_seconds = lower_s + seconds_since(t_finish);
  front.parse_seconds = seconds_since(t_parse) - front.lower_seconds;
  report(a, diags);
  if (!front.ir || diags.has_errors()) return kSceneError;
  if (a.check) {
    if (a.stats) {
      std::cerr << fmt::format("povc stats: parse {:.3f} s, lower {:.3f} s\n", front.parse_seconds,
                               front.lower_seconds);
    }
    return kOk;
  }
  if (a.dump_ir) {
    std::cout << povc::ir::dump(*front.ir);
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
  app.add_option("scene", a.scene, "The scene file (.pov) to read")->required();
  auto* render_flag = app.add_flag("--render", a.render, "Render the scene to an image (the default action)");
  auto* ast_flag = app.add_flag("--dump-ast", a.dump_ast, "Print the scene as parsed (the AST) and exit");
  auto* ir_flag = app.add_flag("--dump-ir", a.dump_ir, "Print the resolved render IR and exit");
  auto* check_flag = app.add_flag(
      "--check", a.check, "Read and resolve the scene, report its errors and warnings, render nothing");
  render_flag->excludes(ast_flag)->excludes(ir_flag)->excludes(check_flag);
  ast_flag->excludes(ir_flag)->excludes(check_flag);
  ir_flag->excludes(check_flag);
  app.add_flag("--json", a.json, "With --dump-ast: print JSON instead of the indented tree")->needs(ast_flag);
  app.add_option("-o,--output", a.output,
                 "Output image (.png, or .ppm); default: SCENE's name with .png here");
  app.add_option("-W,--width", a.width, "Image width in pixels")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  app.add_option("-H,--height", a.height, "Image height in pixels")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  app.add_option(
         "-d,--max-depth", a.max_depth,
         "Maximal recursion depth: 1 traces camera rays only (default: the scene's max_trace_level, or 5)")
      ->check(CLI::Range(1, 256));
  app.add_option("-w,--min-weight", a.min_weight,
                 "Ray weight threshold in [0, 1]: rays of lower weight are not traced (default: the scene's "
                 "adc_bailout, or 1/255)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("-t,--threads", a.threads,
                 "Threads to parse, build and render with (default: one per core the process may use)")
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
  app.add_flag("--stats", a.stats, "Print times, ray counts and tests per ray on stderr");
  app.add_flag("-q,--quiet", a.quiet, "No progress line and no warnings");
  app.add_flag("--werror", a.werror, "Treat warnings as errors");
  app.footer(
      "Exit status: 0 success, 1 error in the scene, 2 bad command line, 3 input/output error, 4 out of\n"
      "memory (or another failure of the system).\n"
      "Example: povc --render scenes/assignment.pov -o assignment.png --max-depth 5 --min-weight 0.004");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "povc: error: " << e.what() << "\n       run 'povc --help' for the options\n";
    return kUsageError;
  }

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
  std::string error;
  auto writer = povc::trace::ImageWriter::open(out, a.width, a.height, a.bit_depth, error);
  if (!writer) {
    std::cerr << "povc: error: " << error << "\n";
    return kIoError;
  }
  double encode_s = 0;
  povc::trace::RenderOptions render_options;
  render_options.width = a.width;
  render_options.height = a.height;
  render_options.progress = !a.quiet && isatty(STDERR_FILENO);
  povc::trace::RenderStats stats;
  // The image goes to the writer band by band; it is never held whole.
  povc::trace::render_rows(
      ir, render_options, *workers,
      [&](const povc::trace::Rows& rows) {
        const auto t = std::chrono::steady_clock::now();
        writer->write_rows(rows);  // an error sticks and is reported by finish()
        encode_s += seconds_since(t);
      },
      &stats);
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
