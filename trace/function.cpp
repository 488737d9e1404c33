#include "trace/function.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trace/noise.h"
#include "trace/pattern.h"

namespace povc::ir {
namespace {

double unary(FnUnary f, double a) {
  switch (f) {
    case FnUnary::Abs: return std::abs(a);
    case FnUnary::Acos: return std::acos(a);
    case FnUnary::Acosh: return std::acosh(a);
    case FnUnary::Asin: return std::asin(a);
    case FnUnary::Asinh: return std::asinh(a);
    case FnUnary::Atan: return std::atan(a);
    case FnUnary::Atanh: return std::atanh(a);
    case FnUnary::Ceil: return std::ceil(a);
    case FnUnary::Cos: return std::cos(a);
    case FnUnary::Cosh: return std::cosh(a);
    case FnUnary::Degrees: return a * (180.0 / std::numbers::pi);
    case FnUnary::Exp: return std::exp(a);
    case FnUnary::Floor: return std::floor(a);
    case FnUnary::Int: return std::trunc(a);
    case FnUnary::Ln: return std::log(a);
    case FnUnary::Log: return std::log10(a);
    case FnUnary::Radians: return a * (std::numbers::pi / 180.0);
    case FnUnary::Sin: return std::sin(a);
    case FnUnary::Sinh: return std::sinh(a);
    case FnUnary::Sqrt: return std::sqrt(a);
    case FnUnary::Tan: return std::tan(a);
    case FnUnary::Tanh: return std::tanh(a);
  }
  return a;
}

int generator_of(double p) {
  const int g = static_cast<int>(p) & 3;
  return g == 0 ? 2 : g;
}

// functions.inc's internal functions, as POV-Ray 3.7.0.10's fnintern.cpp defines them; a[0..2] are
// x, y, z, then their own parameters.
double internal(int id, int generator, const double* a) {
  const double x = a[0], y = a[1], z = a[2];
  switch (id) {
    case 17:  // f_ellipsoid
      return std::sqrt(x * x * a[3] * a[3] + y * y * a[4] * a[4] + z * z * a[5] * a[5]);
    case 57: return std::sqrt(x * x + y * y + z * z);  // f_r
    case 59: {  // f_ridged_mf: H, lacunarity, octaves, offset, gain, noise generator
      const int gen = generator_of(a[8]);
      Vec3 v(x, y, z);
      std::vector<double> weights;
      double freq = 1.0;
      for (int i = 0; i <= a[5]; ++i) {
        weights.push_back(std::pow(freq, -a[3]));
        freq *= a[4];
      }
      auto ridge = [&](const Vec3& q) {
        double s = povc::trace::noise(q, gen) * 2.0 - 1.0;
        if (s < 0.0) s = -s;
        s = a[6] - s;
        return s * s;
      };
      double signal = ridge(v);
      double result = signal;
      for (int i = 1; i < a[5]; ++i) {
        v *= a[4];
        const double weight = std::clamp(signal * a[7], 0.0, 1.0);
        signal = ridge(v) * weight;
        result += signal * weights[static_cast<size_t>(i)];
      }
      return result;
    }
    case 60: {  // f_rounded_box: radius, then the box's half sizes
      const double r = a[3];
      auto out = [&](double p, double half) {
        const double above = p < half - r ? 0.0 : p - (half - r);
        const double below = p > r - half ? 0.0 : (r - half) - p;
        return std::max(below, above);
      };
      const double dx = out(x, a[4]), dy = out(y, a[5]), dz = out(z, a[6]);
      return -r + std::sqrt(dx * dx + dy * dy + dz * dz) - 1e-6;
    }
    case 61: return -a[3] + std::sqrt(x * x + y * y + z * z);  // f_sphere
    case 68: {  // f_superellipsoid: e, n
      const double p = 2 / a[3], n = 1 / a[4];
      return 1 - std::pow(std::pow(std::pow(std::abs(x), p) + std::pow(std::abs(y), p), a[3] * n) +
                              std::pow(std::abs(z), 2 * n),
                          a[4] * 0.5);
    }
    case 69: return std::atan2(x, z);  // f_th
    case 70: {  // f_torus: major, minor radius
      const double ring = std::sqrt(x * x + z * z) - a[3];
      return -a[4] + std::sqrt(ring * ring + y * y);
    }
    case 76: return povc::trace::noise({x, y, z}, generator_of(generator));  // f_noise3d: the scene's
    case 78: return povc::trace::noise({x, y, z}, generator_of(a[3]));  // f_noise_generator
    default: return 0.0;
  }
}

double channel(const std::array<double, 5>& c, int sub) {
  if (sub >= 5) return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2];  // POV-Ray's .gray
  return c[static_cast<size_t>(sub)];
}

// Runs the program on `stack`, which has room for f.stack values.
double run(const Function& f, const double* args, double* stack) {
  double* top = stack;  // one past the last value
  for (const FnInstr& in : f.code) {
    switch (in.op) {
      case FnOp::Const: *top++ = f.constants[in.index]; break;
      case FnOp::Arg: *top++ = args[in.index]; break;
      case FnOp::Neg: top[-1] = -top[-1]; break;
      case FnOp::Not: top[-1] = top[-1] == 0.0 ? 1.0 : 0.0; break;
      case FnOp::Unary: top[-1] = unary(static_cast<FnUnary>(in.index), top[-1]); break;
      case FnOp::Min:
      case FnOp::Max: {
        const size_t n = in.index;
        double* first = top - n;
        double v = first[0];
        for (size_t k = 1; k < n; ++k) v = in.op == FnOp::Min ? std::min(v, first[k]) : std::max(v, first[k]);
        top = first;
        *top++ = v;
        break;
      }
      case FnOp::Select3: {
        top -= 3;
        top[0] = top[0] < 0.0 ? top[1] : top[2];
        ++top;
        break;
      }
      case FnOp::Select4: {
        top -= 4;
        top[0] = top[0] < 0.0 ? top[1] : top[0] == 0.0 ? top[2] : top[3];
        ++top;
        break;
      }
      case FnOp::Call: {
        const Function& g = *f.callees[in.index];
        const size_t n = g.params.size();
        top -= n;
        const double v = evaluate(g, top);
        *top++ = v;
        break;
      }
      case FnOp::Member: {
        top -= 3;
        const double v = channel(evaluate_colour(*f.callees[in.index], top), in.sub);
        *top++ = v;
        break;
      }
      case FnOp::Internal: {
        top -= internal_params(in.index);
        const double v = internal(in.index, in.sub, top);
        *top++ = v;
        break;
      }
      default: {
        const double b = *--top;
        double& a = top[-1];
        switch (in.op) {
          case FnOp::Add: a += b; break;
          case FnOp::Sub: a -= b; break;
          case FnOp::Mul: a *= b; break;
          case FnOp::Div: a /= b; break;
          case FnOp::Lt: a = a < b ? 1.0 : 0.0; break;
          case FnOp::Le: a = a <= b ? 1.0 : 0.0; break;
          case FnOp::Gt: a = a > b ? 1.0 : 0.0; break;
          case FnOp::Ge: a = a >= b ? 1.0 : 0.0; break;
          case FnOp::Eq: a = a == b ? 1.0 : 0.0; break;
          case FnOp::Ne: a = a != b ? 1.0 : 0.0; break;
          case FnOp::And: a = (a != 0.0 && b != 0.0) ? 1.0 : 0.0; break;
          case FnOp::Or: a = (a != 0.0 || b != 0.0) ? 1.0 : 0.0; break;
          case FnOp::Atan2: a = std::atan2(a, b); break;
          case FnOp::Mod: a = std::fmod(a, b); break;
          case FnOp::Pow: a = std::pow(a, b); break;
          default: break;
        }
      }
    }
  }
  return top > stack ? top[-1] : 0.0;
}

}  // namespace

int internal_id(const Function& f) {
  if (f.kind != FunctionKind::Expression || f.code.empty() || f.code.back().op != FnOp::Internal) return -1;
  return f.code.back().index;
}

int internal_params(int id) {
  switch (id) {
    case 57: case 69: case 76: return 3;
    case 61: case 78: return 4;
    case 68: case 70: return 5;
    case 17: return 6;
    case 60: return 7;
    case 59: return 9;
    default: return 0;
  }
}

const char* fn_unary_name(FnUnary f) {
  constexpr const char* kNames[] = {"abs",   "acos", "acosh", "asin",  "asinh", "atan",    "atanh", "ceil",
                                    "cos",   "cosh", "degrees", "exp", "floor", "int",     "ln",    "log",
                                    "radians", "sin", "sinh", "sqrt",  "tan",   "tanh"};
  return kNames[static_cast<int>(f)];
}

double evaluate(const Function& f, const double* args) {
  switch (f.kind) {
    case FunctionKind::Expression: {
      constexpr int kSmall = 32;
      if (f.stack <= kSmall) {
        double stack[kSmall];
        return run(f, args, stack);
      }
      std::vector<double> stack(static_cast<size_t>(f.stack));
      return run(f, args, stack.data());
    }
    case FunctionKind::Pattern: {
      const Pattern& p = f.own->patterns[0];
      return povc::trace::pattern_value(p, povc::trace::pattern_point(p, {args[0], args[1], args[2]}));
    }
    case FunctionKind::Pigment: return channel(evaluate_colour(f, args), 0);
  }
  return 0.0;
}

std::array<double, 5> evaluate_colour(const Function& f, const double* args) {
  if (f.kind != FunctionKind::Pigment) {
    const double v = evaluate(f, args);
    return {v, v, v, v, v};
  }
  const Pigment c = povc::trace::evaluate_pigment(*f.own, f.pigment, {args[0], args[1], args[2]});
  return {c.color.x, c.color.y, c.color.z, c.filter, c.transmit};
}

namespace {

std::string number(double v) {
  std::string s = fmt::format("{}", v);
  return v < 0 ? "(" + s + ")" : s;
}

// The program written back as an expression, each argument in brackets.
std::string expression(const Function& f, const std::vector<std::string>& args,
                       const std::function<std::string(const Function&)>& name_of) {
  if (f.kind != FunctionKind::Expression || internal_id(f) >= 0) {
    const std::string name = name_of ? name_of(f) : std::string("povc_function");
    return fmt::format("{}({}){}", name, fmt::join(args, ", "), f.kind == FunctionKind::Pattern ? ".gray" : "");
  }
  std::vector<std::string> st;
  auto pop = [&] {
    std::string s = std::move(st.back());
    st.pop_back();
    return s;
  };
  auto pop_n = [&](size_t n) {
    std::vector<std::string> out(st.end() - static_cast<std::ptrdiff_t>(n), st.end());
    st.resize(st.size() - n);
    return out;
  };
  for (const FnInstr& in : f.code) {
    switch (in.op) {
      case FnOp::Const: st.push_back(number(f.constants[in.index])); break;
      case FnOp::Arg: st.push_back("(" + args[in.index] + ")"); break;
      case FnOp::Neg: st.push_back("(-" + pop() + ")"); break;
      case FnOp::Not: st.push_back("(!" + pop() + ")"); break;
      case FnOp::Unary:
        st.push_back(fmt::format("{}({})", fn_unary_name(static_cast<FnUnary>(in.index)), pop()));
        break;
      case FnOp::Min:
      case FnOp::Max:
        st.push_back(fmt::format("{}({})", in.op == FnOp::Min ? "min" : "max", fmt::join(pop_n(in.index), ", ")));
        break;
      case FnOp::Select3: st.push_back(fmt::format("select({})", fmt::join(pop_n(3), ", "))); break;
      case FnOp::Select4: st.push_back(fmt::format("select({})", fmt::join(pop_n(4), ", "))); break;
      case FnOp::Call: {
        const Function& g = *f.callees[in.index];
        st.push_back("(" + expression(g, pop_n(g.params.size()), name_of) + ")");
        break;
      }
      case FnOp::Member: {
        constexpr const char* kChannels[] = {"red", "green", "blue", "filter", "transmit", "gray"};
        const Function& g = *f.callees[in.index];
        st.push_back(fmt::format("{}.{}", expression(g, pop_n(3), name_of), kChannels[in.sub]));
        break;
      }
      default: {
        const std::string b = pop();
        const std::string a = pop();
        const char* op = "+";
        switch (in.op) {
          case FnOp::Sub: op = "-"; break;
          case FnOp::Mul: op = "*"; break;
          case FnOp::Div: op = "/"; break;
          case FnOp::Lt: op = "<"; break;
          case FnOp::Le: op = "<="; break;
          case FnOp::Gt: op = ">"; break;
          case FnOp::Ge: op = ">="; break;
          case FnOp::Eq: op = "="; break;
          case FnOp::Ne: op = "!="; break;
          case FnOp::And: op = "&"; break;
          case FnOp::Or: op = "|"; break;
          case FnOp::Atan2: st.push_back(fmt::format("atan2({}, {})", a, b)); continue;
          case FnOp::Mod: st.push_back(fmt::format("mod({}, {})", a, b)); continue;
          case FnOp::Pow: st.push_back(fmt::format("pow({}, {})", a, b)); continue;
          default: break;
        }
        st.push_back(fmt::format("({} {} {})", a, op, b));
      }
    }
  }
  return st.empty() ? std::string("0") : st.back();
}

}  // namespace

std::string function_expression(const Function& f, const std::vector<std::string>& args,
                                const std::function<std::string(const Function&)>& name_of) {
  return expression(f, args, name_of);
}

}  // namespace povc::ir
