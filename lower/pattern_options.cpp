// What some patterns take after their keyword (spiral's arms, a fractal's iterations and
// constant) and the modifiers only they take (crackle's form, metric, offset and solid; the
// fractals' exponent, interior and exterior), read alike in pigments and normals with POV-Ray
// 3.7's meaning (its Parse_Pattern).
#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/interp.h"

namespace povc::lower {

using grammar::kw;

namespace {

// POV-Ray's highest fractal exponent.
constexpr int kMaxFractalExponent = 33;

bool is_mandel_or_julia(const ir::Fractal& f) {
  return f.kind == ir::FractalKind::Mandel || f.kind == ir::FractalKind::Julia;
}

}  // namespace

int Interpreter::read_int_at_least(int least, What what) {
  const Tok at = peek();
  const double v = read_float(what);
  if (!(v >= least) || !(v < 2147483647.0))
    fail(at.range, fmt::format("{} must be a whole number of at least {}, not {}", what.str(), least, v));
  return static_cast<int>(v);
}

// julia's constant: `<re, im>` (a float stands for both).
void Interpreter::read_julia_constant(ir::Fractal& f) {
  const Value c = read_numeric({"julia's constant (a 2-vector <re, im>)"});
  f.julia_re = c.c[0];
  f.julia_im = c.kind == NumKind::Float ? c.c[0] : c.c[1];
  accept_punct(',');
}

void Interpreter::read_pattern_arguments(const Tok& word, ir::Pattern& p) {
  switch (word.id) {
    case kw("gradient"): {
      // POV-Ray uses the direction only: the vector is normalised.
      const Tok at = peek();
      const Vec3 g = read_vector("the gradient's direction (a vector)");
      const double len = glm::length(g);
      if (!(len > 0) || !std::isfinite(len)) fail(at.range, "the gradient's direction must not be zero");
      p.gradient = g / len;
      return;
    }
    case kw("crackle"): p.crackle = ir::Crackle{}; return;
    case kw("tiling"): {
      // POV-Ray keeps the number in a byte; a number it has no tiling for is tiling 1.
      const Tok at = peek();
      const double v = read_float("the tiling's number (1 to 27)");
      if (!(v > -1 && v < 256)) fail(at.range, fmt::format("the tiling's number is 1 to 27, not {}", v));
      p.tiling = static_cast<int>(v);
      return;
    }
    case kw("spiral1"):
    case kw("spiral2"):
      // POV-Ray keeps the arms in a short and gives the spirals a triangle wave.
      p.arms = static_cast<int>(static_cast<short>(read_float("the spiral's number of arms (a float)")));
      p.wave = ir::Wave::Triangle;
      return;
    case kw("mandel"):
      p.fractal = ir::Fractal{};
      p.fractal.kind = ir::FractalKind::Mandel;
      p.fractal.iterations = read_int_at_least(1, "mandel's iterations");
      return;
    case kw("julia"):
      p.fractal = ir::Fractal{};
      p.fractal.kind = ir::FractalKind::Julia;
      read_julia_constant(p.fractal);
      p.fractal.iterations = read_int_at_least(1, "julia's iterations");
      return;
    case kw("magnet"): {
      p.fractal = ir::Fractal{};
      const Tok at = peek();
      const double type = read_float("the magnet's type (1 or 2)");
      if (type != 1 && type != 2) fail(at.range, fmt::format("the magnet's type is 1 or 2, not {}", type));
      const Tok form = peek();
      if (form.is_kw(kw("mandel"))) {
        skip();
        p.fractal.kind = type == 1 ? ir::FractalKind::Magnet1Mandel : ir::FractalKind::Magnet2Mandel;
      } else if (form.is_kw(kw("julia"))) {
        skip();
        p.fractal.kind = type == 1 ? ir::FractalKind::Magnet1Julia : ir::FractalKind::Magnet2Julia;
        read_julia_constant(p.fractal);
      } else {
        fail(form.range, "expected 'mandel' or 'julia' after the magnet's type", "write 'magnet 1 mandel 50'");
      }
      p.fractal.iterations = read_int_at_least(1, "the magnet's iterations");
      return;
    }
    default: return;
  }
}

bool Interpreter::read_pattern_option(const Tok& t, ir::Pattern& p) {
  using K = ir::PatternKind;
  const bool crackle = p.kind == K::Crackle;
  const bool fractal = p.kind == K::Fractal;
  auto only_in = [&](bool ok, std::string_view patterns) {
    if (!ok) fail(t.range, fmt::format("'{}' applies only to {}, as in POV-Ray", t.text, patterns));
  };
  const What name{"a value after '{}'", t.text};
  switch (t.id) {
    case kw("form"):
      skip();
      only_in(crackle, "crackle");
      p.crackle.form = read_vector("crackle's form (a vector)");
      return true;
    case kw("metric"): {
      skip();
      only_in(crackle, "crackle");
      // A vector for older scenes' sake: POV-Ray uses its x.
      const Value v = read_numeric({"crackle's metric (a float)"});
      p.crackle.metric = v.c[0];
      return true;
    }
    case kw("offset"):
      skip();
      only_in(crackle, "crackle");
      p.crackle.offset = read_float(name);
      return true;
    case kw("solid"):
      skip();
      only_in(crackle, "crackle");
      p.crackle.solid = true;
      return true;
    case kw("exponent"): {
      skip();
      only_in(fractal && is_mandel_or_julia(p.fractal), "mandel or julia");
      const Tok at = peek();
      const double e = read_float("the fractal's exponent (a float)");
      const int n = std::isfinite(e) ? static_cast<int>(e) : 0;
      if (n >= 2 && n <= kMaxFractalExponent) {
        p.fractal.exponent = n;
      } else {
        warning(at.range, fmt::format("the exponent {} is not one of 2 to {}: the default 2 is used, as in POV-Ray",
                                      e, kMaxFractalExponent));
        p.fractal.exponent = 2;
      }
      return true;
    }
    case kw("interior"):
    case kw("exterior"): {
      skip();
      only_in(fractal, "mandel, julia or magnet");
      const bool inside = t.id == kw("interior");
      const Tok at = peek();
      const double type = read_float(name);
      const int most = inside ? 6 : 8;
      if (!(type >= 0 && type < most + 1))
        fail(at.range, fmt::format("the fractal's {} type is 0 to {}, not {}", t.text, most, type));
      accept_punct(',');
      const double factor = read_float(fmt::format("the {} factor (a float)", t.text));
      if (inside) {
        p.fractal.interior_type = static_cast<int>(type);
        p.fractal.interior_factor = factor;
      } else {
        p.fractal.exterior_type = static_cast<int>(type);
        p.fractal.exterior_factor = factor;
      }
      if (!inside && (type == 7 || type == 8) && !(factor >= 1))
        fail(at.range, fmt::format("exterior type {} needs a factor of at least 1, not {}", type, factor));
      return true;
    }
    default: return false;
  }
}

}  // namespace povc::lower
