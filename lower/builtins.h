// POV-Ray 3.7's built-in functions of the scene language, computed as POV-Ray 3.7.0.10 computes them
// (same formulas, same order of floating-point operations, same integer conversions), so a scene
// that prints them gets POV-Ray's text byte for byte. Self-contained: the standard library, fmt,
// GLM and trace/noise (for vturbulence); no AST, no diagnostics. A call that POV-Ray rejects
// returns an error and one that POV-Ray warns about returns a warning: the caller turns either
// into a diagnostic at the call.
//
// Strings: POV-Ray's strings are NUL-terminated arrays of UCS-2 code units. Here they are
// std::string in UTF-8 whose code points are those units (never above U+FFFF, never U+0000; a lone
// surrogate from chr(0xD800) is kept as its 3-byte form). Lengths, positions and comparisons count
// code points, as POV-Ray counts units.
//
// Most names are also C's (sin, log, strlen, ...): call them qualified, builtins::sin(x).
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace povc::lower::builtins {

// ---- results --------------------------------------------------------------------------------

// What a built-in returns: a value, or an error (POV-Ray stops parsing), plus perhaps a warning
// (POV-Ray goes on with `value`). The messages are povc's words for POV-Ray's meaning.
template <class T>
struct Result {
  T value{};
  std::string error;    // non-empty: the call fails and `value` means nothing
  std::string warning;  // non-empty: the call succeeds, but POV-Ray warns

  bool ok() const { return error.empty(); }
  static Result failure(std::string message) { return {T{}, std::move(message), {}}; }
};

// ---- numbers as POV-Ray converts and tests them ---------------------------------------------

// POV-Ray's EPSILON: a float is true when |x| > 1e-10 (so 1e-10 itself is false); =, !=, <= and
// >= treat values closer than that as equal; < and > are exact.
inline constexpr double kEpsilon = 1e-10;

// POV-Ray converts floats to integers with a C cast, which on x86-64 truncates toward zero and
// gives INT_MIN (-2147483648) for NaN and for anything out of int's range: int(3e9) is
// -2147483648.
int to_int(double x);

bool is_true(double x);                  // |x| > kEpsilon; NaN is false
bool equal(double a, double b);          // !is_true(a - b): NaN = anything is true
bool not_equal(double a, double b);      // is_true(a - b)
bool less(double a, double b);           // a < b, no epsilon
bool greater(double a, double b);        // a > b, no epsilon
bool less_equal(double a, double b);     // a <= b or equal(a, b)
bool greater_equal(double a, double b);  // a >= b or equal(a, b)

// a / b. A zero divisor (exactly 0.0, not within epsilon) gives +inf whatever the signs, with a
// warning: -1/0 and 0/0 are +inf too.
Result<double> divide(double a, double b);

// ---- float functions ------------------------------------------------------------------------

double abs(double x);
Result<double> acos(double x);  // outside [-1, 1]: clamped to it, with a warning
double acosh(double x);         // libm's: acosh(0.5) is NaN, no message
Result<double> asin(double x);  // outside [-1, 1]: clamped to it, with a warning
double asinh(double x);
double atan(double x);
Result<double> atan2(double y, double x);  // error when both |y| and |x| are <= kEpsilon
double atanh(double x);                    // libm's: atanh(1) is inf, atanh(2) NaN
double ceil(double x);
double cos(double x);
double cosh(double x);
double degrees(double radians);  // x / (pi / 180)
double div(double a, double b);  // to_int(a / b): div(1, 0) is -2147483648
double exp(double x);
double floor(double x);
double int_part(double x);                 // int(x): to_int(x), so int(-2.7) is -2
Result<double> ln(double x);               // error for x <= 0
Result<double> log(double x);              // base 10; error for x <= 0
double max(std::span<const double> args);  // left to right, (a < b) ? b : a: max(NaN, 1) is NaN,
double min(std::span<const double> args);  // max(1, NaN) is 1; min likewise with (b < a)
double mod(double a, double b);            // fmod: the sign of a; mod(1, 0) is NaN, no message
Result<double> pow(double a, double b);    // error for pow(0, 0); pow(-8, 1/3) is NaN, no message
double radians(double degrees);            // x * (pi / 180)
double select(double x, double if_negative, double otherwise);  // 3 arguments: x < 0, no epsilon
double select(double x, double if_negative, double if_zero, double if_positive);  // exact 0; NaN: positive
double sin(double x);
double sinh(double x);
Result<double> sqrt(double x);  // error for x < 0 (sqrt(-0) is -0)
double sqr(double x);           // x * x. POV-Ray 3.7.0.10 rejects sqr() in scenes (3.8 has it)
double tan(double x);
double tanh(double x);

// bitwise_and/or/xor(A, B, ...): each argument through to_int, then combined left to right.
double bitwise_and(std::span<const double> args);
double bitwise_or(std::span<const double> args);
double bitwise_xor(std::span<const double> args);

// ---- rand and seed --------------------------------------------------------------------------

// One stream of POV-Ray's rand(): a 32-bit linear congruential generator,
// state = state * 1812433253 + 12345 (mod 2^32), and rand() = state / (2^32 - 1), so 0 and 1 are
// both possible. seed(N) starts the state at to_int(N) (as unsigned): seed(2.7) is seed(2),
// seed(-0.5) is seed(0), and every seed past int's range is seed(-2147483648).
class RandomStream {
 public:
  explicit RandomStream(double seed);
  double next();  // what the next rand(S) returns
  std::uint32_t state() const { return state_; }

 private:
  std::uint32_t state_;
};

// The scene's streams, as `seed` and `rand` use them: seed(N) starts a stream and returns its
// number (0 for the first seed() of the scene, then 1, 2, ...), which is what a scene stores;
// rand(S) draws from stream to_int(S), an error if there is no such stream.
class RandomStreams {
 public:
  double seed(double n);
  Result<double> rand(double stream);

 private:
  std::vector<RandomStream> streams_;
};

// ---- strings --------------------------------------------------------------------------------

// str(A, L, P): printf's %f. L > 0 pads with blanks to L characters, L < 0 with zeros to |L|
// (after the sign); P is the number of decimals, P < 0 printf's default of 6. L and P go through
// to_int. A result longer than 254 characters is printed with %g instead (1e300 gives "1e+300"),
// and if that is still too long the result is "<invalid>". inf and NaN print as printf prints
// them ("inf", "-nan").
std::string str(double value, double width, double precision);

// vstr(N, V, S, L, P): the first N components of V (N through to_int, then clamped to 2..5), each
// as str() formats it but with no %g fallback, joined by S. Components at and past `v_size` print
// as 0: a float promoted to a vector here is <F, 0, 0, 0, 0>, not <F, F, F, F, F>. POV-Ray formats
// each component into a 768-byte buffer and crashes past it: a component longer than 767
// characters is an error here.
Result<std::string> vstr(double n, const std::array<double, 5>& v, int v_size, std::string_view separator,
                         double width, double precision);

std::string concat(std::span<const std::string> parts);

// chr(N): the one-character string of code unit to_int(N); error outside 0..65535. chr(0) is "",
// since POV-Ray's strings end at a NUL.
Result<std::string> chr(double code);

double asc(std::string_view s);     // the first code unit, 0 for ""
double strlen(std::string_view s);  // in code points
// strupr/strlwr change ASCII letters only; any code point above 127 brings a warning.
Result<std::string> strupr(std::string_view s);
Result<std::string> strlwr(std::string_view s);

// substr(S, P, L): L code points from position P (1-based), P and L through to_int. An error when
// P < 0, L < 0 or P + L - 1 > strlen(S). P = 0 passes that test; POV-Ray then reads the unit
// before the string, which on glibc is 0, so the result is "".
Result<std::string> substr(std::string_view s, double position, double length);

// strcmp(S1, S2): the difference of the first two code units that differ (the shorter string's
// end counting as 0), so strcmp("a", "abc") is -98 and strcmp("A", "a") -32; 0 when equal. The
// string comparison operators (<, =, ... between strings) test this value against 0.
double strcmp(std::string_view a, std::string_view b);

// val(S): C's atof of to_c_string(S): leading blanks skipped, the longest number prefix taken
// ("12abc" is 12, "1e" is 1, "0x10" is 16, "inf" is inf), 0 when there is none ("", "abc",
// "- 3"). Assumes the process runs in the "C" numeric locale, as povc does.
double val(std::string_view s);

// What POV-Ray hands to C for a string (val(), datetime()'s format, file names) and writes out
// (#debug, #write): every code point above 127 becomes a blank.
std::string to_c_string(std::string_view s);

// datetime(F [, FMT]): the instant F days after 2000-01-01 00:00 UTC, rounded to the second as
// POV-Ray rounds it (floor((F + 10957) * 24 * 60 * 60 + 0.5) seconds since 1970, multiplied in
// that order), formatted by strftime with FMT (default "%Y-%m-%d %H:%M:%SZ"). Errors: an empty
// FMT, one over 200 characters, a result that is empty or over 199 characters, a year outside
// 1400..9999. %Z and %z print nothing. F = inf or NaN gives 1970-01-01 00:00:00, as POV-Ray's
// overflowing conversion does. strftime uses the process's LC_TIME locale ("C" unless povc sets
// one).
Result<std::string> datetime(double days, std::optional<std::string_view> format = std::nullopt);

// `now`: days since 2000-01-01 00:00 UTC, to the microsecond, from the system clock.
double now();

// ---- vectors --------------------------------------------------------------------------------

double vdot(const glm::dvec3& a, const glm::dvec3& b);
double vlength(const glm::dvec3& v);
glm::dvec3 vcross(const glm::dvec3& a, const glm::dvec3& b);
// <0,0,0> gives <0,0,0> with a warning (a "possible error" in POV-Ray).
Result<glm::dvec3> vnormalize(const glm::dvec3& v);
// vrotate(A, B): A rotated as `rotate B` rotates a point: about x by B.x degrees, then y, then z,
// in POV-Ray's left-handed coordinates (rotate <90,0,0> takes y to z).
glm::dvec3 vrotate(const glm::dvec3& point, const glm::dvec3& degrees);
// vaxis_rotate(A, B, F): A rotated F degrees about the axis B (through the origin). A zero axis
// gives NaN components, as in POV-Ray.
glm::dvec3 vaxis_rotate(const glm::dvec3& point, const glm::dvec3& axis, double degrees);

// vturbulence(Lambda, Omega, Octaves, A): the turbulence displacement at A (POV-Ray's
// DTurbulence, trace/noise.h), with Octaves through to_int and clamped to 1..10.
glm::dvec3 vturbulence(double lambda, double omega, double octaves, const glm::dvec3& point);

}  // namespace povc::lower::builtins
