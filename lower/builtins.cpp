// POV-Ray 3.7's built-in functions. Each one follows POV-Ray's own formula and order of operations
// (found by experiment against POV-Ray 3.7.0.10), since a different but equivalent formula can
// round differently and change a printed digit.
#include "lower/builtins.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <vector>

#include "trace/noise.h"

namespace povc::lower::builtins {

namespace {

// POV-Ray's M_PI_180, the literal it scales degrees by.
constexpr double kPiOver180 = 0.01745329251994329576;

// ---- UTF-8 <-> code units -------------------------------------------------------------------

// Appends one UCS-2 code unit as UTF-8; a lone surrogate keeps its 3-byte form.
void append_unit(std::string& out, char16_t unit) {
  const unsigned u = unit;
  if (u < 0x80) {
    out += static_cast<char>(u);
  } else if (u < 0x800) {
    out += static_cast<char>(0xC0 | (u >> 6));
    out += static_cast<char>(0x80 | (u & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (u >> 12));
    out += static_cast<char>(0x80 | ((u >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (u & 0x3F));
  }
}

bool is_continuation(std::string_view s, size_t i) {
  return i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80;
}

// Reads the code unit at s[i] and moves i past it. Beyond the BMP is U+FFFD, as POV-Ray's UTF-8
// reader makes it; a malformed byte reads as its own value.
char16_t next_unit(std::string_view s, size_t& i) {
  const unsigned lead = static_cast<unsigned char>(s[i]);
  if (lead >= 0xC0 && lead < 0xE0 && is_continuation(s, i + 1)) {
    const unsigned u = ((lead & 0x1F) << 6) | (s[i + 1] & 0x3F);
    i += 2;
    return static_cast<char16_t>(u);
  }
  if (lead >= 0xE0 && lead < 0xF0 && is_continuation(s, i + 1) && is_continuation(s, i + 2)) {
    const unsigned u = ((lead & 0x0F) << 12) | ((s[i + 1] & 0x3F) << 6) | (s[i + 2] & 0x3F);
    i += 3;
    return static_cast<char16_t>(u);
  }
  if (lead >= 0xF0 && lead < 0xF8 && is_continuation(s, i + 1) && is_continuation(s, i + 2) &&
      is_continuation(s, i + 3)) {
    i += 4;
    return u'\uFFFD';
  }
  i += 1;
  return static_cast<char16_t>(lead);
}

std::u16string to_units(std::string_view s) {
  std::u16string units;
  for (size_t i = 0; i < s.size();) units += next_unit(s, i);
  return units;
}

std::string from_units(std::u16string_view units) {
  std::string out;
  for (char16_t u : units) append_unit(out, u);
  return out;
}

// ---- printf-style formatting ----------------------------------------------------------------

// The printf conversion POV-Ray builds for str() and vstr(): "%", then the width (L > 0), or "0"
// and |L| (L < 0), then ".P" when P >= 0, then the conversion letter.
std::string number_format(int width, int precision, char conversion) {
  std::string f = "%";
  if (width > 0) f += fmt::format("{}", width);
  if (width < 0) f += fmt::format("0{}", -static_cast<long long>(width));
  if (precision >= 0) f += fmt::format(".{}", precision);
  f += conversion;
  return f;
}

// snprintf of one double; the caller keeps width and precision small enough to format.
std::string printf_double(const std::string& format, double value) {
  const int n = std::snprintf(nullptr, 0, format.c_str(), value);
  if (n < 0) return {};
  std::vector<char> buffer(static_cast<size_t>(n) + 1);
  std::snprintf(buffer.data(), buffer.size(), format.c_str(), value);
  return std::string(buffer.data(), static_cast<size_t>(n));
}

// Digits past ~770 are zeros that %g drops, so a larger %g precision prints the same.
constexpr int kLargestUsefulGPrecision = 1100;

// ---- 4x4 matrices as POV-Ray multiplies them (row vectors: p' = p * M) ------------------------

using Matrix = std::array<std::array<double, 4>, 4>;

Matrix identity() {
  Matrix m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}

// result = result * m, each entry summed in POV-Ray's order.
void multiply_in_place(Matrix& result, const Matrix& m) {
  for (int i = 0; i < 4; ++i) {
    const std::array<double, 4> row = result[i];
    for (int j = 0; j < 4; ++j)
      result[i][j] = row[0] * m[0][j] + row[1] * m[1][j] + row[2] * m[2][j] + row[3] * m[3][j];
  }
}

glm::dvec3 transform_point(const glm::dvec3& p, const Matrix& m) {
  glm::dvec3 r;
  for (int i = 0; i < 3; ++i) r[i] = p.x * m[0][i] + p.y * m[1][i] + p.z * m[2][i] + m[3][i];
  return r;
}

// The matrix of POV-Ray's `rotate degrees`: x first, then y, then z.
Matrix rotation_matrix(const glm::dvec3& degrees) {
  const glm::dvec3 r = degrees * kPiOver180;
  const double cx = std::cos(r.x), sx = std::sin(r.x);
  const double cy = std::cos(r.y), sy = std::sin(r.y);
  const double cz = std::cos(r.z), sz = std::sin(r.z);
  Matrix m = identity();
  m[1][1] = cx;
  m[2][2] = cx;
  m[1][2] = sx;
  m[2][1] = 0.0 - sx;
  Matrix about_y = identity();
  about_y[0][0] = cy;
  about_y[2][2] = cy;
  about_y[0][2] = 0.0 - sy;
  about_y[2][0] = sy;
  multiply_in_place(m, about_y);
  Matrix about_z = identity();
  about_z[0][0] = cz;
  about_z[1][1] = cz;
  about_z[0][1] = sz;
  about_z[1][0] = 0.0 - sz;
  multiply_in_place(m, about_z);
  return m;
}

// Rotation by `radians` about the unit axis through the origin (POV-Ray's axis rotation).
Matrix axis_rotation_matrix(const glm::dvec3& axis, double radians) {
  const double reciprocal = 1.0 / std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  const glm::dvec3 v(axis.x * reciprocal, axis.y * reciprocal, axis.z * reciprocal);
  const double c = std::cos(radians), s = std::sin(radians);
  Matrix m = identity();
  m[0][0] = v.x * v.x + c * (1.0 - v.x * v.x);
  m[0][1] = v.x * v.y * (1.0 - c) + v.z * s;
  m[0][2] = v.x * v.z * (1.0 - c) - v.y * s;
  m[1][0] = v.x * v.y * (1.0 - c) - v.z * s;
  m[1][1] = v.y * v.y + c * (1.0 - v.y * v.y);
  m[1][2] = v.y * v.z * (1.0 - c) + v.x * s;
  m[2][0] = v.x * v.z * (1.0 - c) + v.y * s;
  m[2][1] = v.y * v.z * (1.0 - c) - v.x * s;
  m[2][2] = v.z * v.z + c * (1.0 - v.z * v.z);
  return m;
}

// ---- calendar -------------------------------------------------------------------------------

// A C cast to int64 on x86-64: truncation, and INT64_MIN for NaN and anything out of range.
std::int64_t to_int64(double x) {
  if (!(x >= -9223372036854775808.0 && x < 9223372036854775808.0)) return INT64_MIN;
  return static_cast<std::int64_t>(x);
}

struct CivilDate {
  std::int64_t year;
  int month, day;  // 1-based
};

// The Gregorian date of a Julian day number (Fliegel and Van Flandern's integer algorithm).
CivilDate civil_from_julian_day(std::int64_t jdn) {
  const std::int64_t a = jdn + 32044;
  const std::int64_t b = (4 * a + 3) / 146097;
  const std::int64_t c = a - 146097 * b / 4;
  const std::int64_t d = (4 * c + 3) / 1461;
  const std::int64_t e = c - 1461 * d / 4;
  const std::int64_t m = (5 * e + 2) / 153;
  return {100 * b + d - 4800 + m / 10, static_cast<int>(m + 3 - 12 * (m / 10)),
          static_cast<int>(e - (153 * m + 2) / 5 + 1)};
}

bool is_leap_year(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int day_of_year(const CivilDate& d) {  // 0-based, as tm_yday
  static constexpr int kBeforeMonth[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  return kBeforeMonth[d.month - 1] + d.day - 1 + (d.month > 2 && is_leap_year(d.year) ? 1 : 0);
}

constexpr std::int64_t kMicrosecondsPerDay = 86400LL * 1000000LL;
constexpr std::int64_t kJulianDayOf1970 = 2440588;

// POV-Ray's clock (boost's posix_time) keeps microseconds since Julian day 0 in an int64 whose
// arithmetic wraps, with its three extreme values meaning infinities and "not a time"; the year
// must be 1400..9999. This follows it from a time_t, wrapping included (so datetime(inf) is 1970).
Result<std::tm> broken_down_time(std::int64_t seconds_since_1970) {
  const auto wrapping_mul = [](std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b));
  };
  const auto wrapping_add = [](std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b));
  };
  const std::int64_t since_1970 = wrapping_mul(seconds_since_1970, 1000000);
  if (since_1970 == INT64_MIN || since_1970 >= INT64_MAX - 1)
    return Result<std::tm>::failure("datetime(): the time is out of range");
  const std::int64_t ticks = wrapping_add(wrapping_mul(kJulianDayOf1970, kMicrosecondsPerDay), since_1970);
  // A negative count is long before 1400.
  const CivilDate date = ticks < 0 ? CivilDate{0, 1, 1} : civil_from_julian_day(ticks / kMicrosecondsPerDay);
  const std::int64_t time_of_day = ticks < 0 ? 0 : (ticks % kMicrosecondsPerDay) / 1000000;
  if (date.year < 1400 || date.year > 9999)
    return Result<std::tm>::failure("datetime(): the year is outside 1400..9999");
  std::tm t{};
  t.tm_year = static_cast<int>(date.year - 1900);
  t.tm_mon = date.month - 1;
  t.tm_mday = date.day;
  t.tm_hour = static_cast<int>(time_of_day / 3600);
  t.tm_min = static_cast<int>(time_of_day / 60 % 60);
  t.tm_sec = static_cast<int>(time_of_day % 60);
  t.tm_wday = static_cast<int>((ticks / kMicrosecondsPerDay + 1) % 7);
  t.tm_yday = day_of_year(date);
  t.tm_isdst = -1;  // as boost's to_tm: strftime then prints nothing for %z and %Z
  return {t, {}, {}};
}

}  // namespace

// ---- numbers --------------------------------------------------------------------------------

int to_int(double x) {
  if (!(x > -2147483649.0 && x < 2147483648.0)) return INT_MIN;
  return static_cast<int>(x);
}

bool is_true(double x) { return std::fabs(x) > kEpsilon; }
bool equal(double a, double b) { return !is_true(a - b); }
bool not_equal(double a, double b) { return is_true(a - b); }
bool less(double a, double b) { return a < b; }
bool greater(double a, double b) { return a > b; }
bool less_equal(double a, double b) { return a <= b || equal(a, b); }
bool greater_equal(double a, double b) { return a >= b || equal(a, b); }

Result<double> divide(double a, double b) {
  if (b == 0.0) return {HUGE_VAL, {}, "division by zero: the result is taken as +infinity"};
  return {a / b, {}, {}};
}

// ---- float functions ------------------------------------------------------------------------

namespace {

// POV-Ray's acos and asin clamp an argument outside [-1, 1] and warn.
Result<double> clamped_inverse_trig(double x, double (*f)(double), const char* name) {
  if (x > 1.0 || x < -1.0)
    return {f(x > 1.0 ? 1.0 : -1.0), {}, fmt::format("{}({}) is outside [-1, 1]: clamped to it", name, x)};
  return {f(x), {}, {}};
}

using BitOp = int (*)(int, int);

double fold_bits(std::span<const double> args, BitOp op) {
  if (args.empty()) return 0.0;
  int bits = to_int(args[0]);
  for (size_t i = 1; i < args.size(); ++i) bits = op(bits, to_int(args[i]));
  return static_cast<double>(bits);
}

}  // namespace

double abs(double x) { return std::fabs(x); }
Result<double> acos(double x) {
  return clamped_inverse_trig(
      x, [](double v) { return std::acos(v); }, "acos");
}
double acosh(double x) { return std::acosh(x); }
Result<double> asin(double x) {
  return clamped_inverse_trig(
      x, [](double v) { return std::asin(v); }, "asin");
}
double asinh(double x) { return std::asinh(x); }
double atan(double x) { return std::atan(x); }

Result<double> atan2(double y, double x) {
  if (!is_true(y) && !is_true(x))
    return Result<double>::failure(
        fmt::format("atan2({}, {}) is undefined: both arguments are 0 (within 1e-10)", y, x));
  return {std::atan2(y, x), {}, {}};
}

double atanh(double x) { return std::atanh(x); }
double ceil(double x) { return std::ceil(x); }
double cos(double x) { return std::cos(x); }
double cosh(double x) { return std::cosh(x); }
double degrees(double radians) { return radians / kPiOver180; }
double div(double a, double b) { return static_cast<double>(to_int(a / b)); }
double exp(double x) { return std::exp(x); }
double floor(double x) { return std::floor(x); }
double int_part(double x) { return static_cast<double>(to_int(x)); }

Result<double> ln(double x) {
  if (x <= 0.0)
    return Result<double>::failure(fmt::format("ln({}) is undefined: the argument must be positive", x));
  return {std::log(x), {}, {}};
}

Result<double> log(double x) {
  if (x <= 0.0)
    return Result<double>::failure(fmt::format("log({}) is undefined: the argument must be positive", x));
  return {std::log10(x), {}, {}};
}

double max(std::span<const double> args) {
  if (args.empty()) return 0.0;
  double m = args[0];
  for (size_t i = 1; i < args.size(); ++i) m = (m < args[i]) ? args[i] : m;
  return m;
}

double min(std::span<const double> args) {
  if (args.empty()) return 0.0;
  double m = args[0];
  for (size_t i = 1; i < args.size(); ++i) m = (args[i] < m) ? args[i] : m;
  return m;
}

double mod(double a, double b) { return std::fmod(a, b); }

Result<double> pow(double a, double b) {
  if (a == 0.0 && b == 0.0) return Result<double>::failure("pow(0, 0) is undefined");
  return {std::pow(a, b), {}, {}};
}

double radians(double degrees) { return degrees * kPiOver180; }
double select(double x, double if_negative, double otherwise) { return x < 0.0 ? if_negative : otherwise; }

double select(double x, double if_negative, double if_zero, double if_positive) {
  if (x < 0.0) return if_negative;
  if (x == 0.0) return if_zero;
  return if_positive;
}

double sin(double x) { return std::sin(x); }
double sinh(double x) { return std::sinh(x); }

Result<double> sqrt(double x) {
  if (x < 0.0)
    return Result<double>::failure(fmt::format("sqrt({}) is undefined: the argument is negative", x));
  return {std::sqrt(x), {}, {}};
}

double sqr(double x) { return x * x; }
double tan(double x) { return std::tan(x); }
double tanh(double x) { return std::tanh(x); }

double bitwise_and(std::span<const double> args) {
  return fold_bits(args, [](int a, int b) { return a & b; });
}
double bitwise_or(std::span<const double> args) {
  return fold_bits(args, [](int a, int b) { return a | b; });
}
double bitwise_xor(std::span<const double> args) {
  return fold_bits(args, [](int a, int b) { return a ^ b; });
}

// ---- rand -----------------------------------------------------------------------------------

RandomStream::RandomStream(double seed) : state_(static_cast<std::uint32_t>(to_int(seed))) {}

double RandomStream::next() {
  state_ = state_ * 1812433253u + 12345u;
  return static_cast<double>(state_) / 4294967295.0;
}

double RandomStreams::seed(double n) {
  streams_.emplace_back(n);
  return static_cast<double>(streams_.size() - 1);
}

Result<double> RandomStreams::rand(double stream) {
  const int i = to_int(stream);
  if (i < 0 || static_cast<size_t>(i) >= streams_.size())
    return Result<double>::failure(fmt::format("rand({}): no seed() made stream {}", stream, i));
  return {streams_[static_cast<size_t>(i)].next(), {}, {}};
}

// ---- strings --------------------------------------------------------------------------------

namespace {
constexpr size_t kStrLongest = 254;   // str() formats into 256 bytes and keeps what fits in 255
constexpr size_t kVstrLongest = 767;  // vstr() formats each component into 768 bytes
}  // namespace

std::string str(double value, double width, double precision) {
  const int l = to_int(width), p = to_int(precision);
  // Either conversion is at least |L| long, and INT_MIN makes printf fail.
  if (l == INT_MIN || static_cast<size_t>(std::abs(l)) > kStrLongest) return "<invalid>";
  if (p <= static_cast<int>(kStrLongest) - 2) {  // else %f needs P + 2 characters or more
    std::string fixed = printf_double(number_format(l, p, 'f'), value);
    if (fixed.size() <= kStrLongest) return fixed;
  }
  std::string general = printf_double(number_format(l, std::min(p, kLargestUsefulGPrecision), 'g'), value);
  return general.size() <= kStrLongest ? general : "<invalid>";
}

Result<std::string> vstr(double n, const std::array<double, 5>& v, int v_size, std::string_view separator,
                         double width, double precision) {
  const int components = std::clamp(to_int(n), 2, 5);
  const int l = to_int(width), p = to_int(precision);
  // With L = INT_MIN, printf fails and each of POV-Ray's components is empty.
  const bool printf_fails = l == INT_MIN;
  const auto too_long = [] {
    return Result<std::string>::failure(fmt::format(
        "vstr(): a component is longer than {} characters, which crashes POV-Ray 3.7", kVstrLongest));
  };
  if (!printf_fails &&
      (static_cast<size_t>(std::abs(l)) > kVstrLongest || p > static_cast<int>(kVstrLongest) - 2))
    return too_long();
  const std::string format = printf_fails ? std::string() : number_format(l, p, 'f');
  std::string out;
  for (int i = 0; i < components; ++i) {
    if (i > 0) out += separator;
    if (printf_fails) continue;
    const std::string text = printf_double(format, i < v_size ? v[i] : 0.0);
    if (text.size() > kVstrLongest) return too_long();
    out += text;
  }
  return {out, {}, {}};
}

std::string concat(std::span<const std::string> parts) {
  std::string out;
  for (const std::string& p : parts) out += p;
  return out;
}

Result<std::string> chr(double code) {
  const int c = to_int(code);
  if (c < 0 || c > 65535)
    return Result<std::string>::failure(fmt::format("chr({}): a character code must be 0 to 65535", c));
  std::string out;
  if (c != 0) append_unit(out, static_cast<char16_t>(c));
  return {out, {}, {}};
}

double asc(std::string_view s) {
  if (s.empty()) return 0.0;
  size_t i = 0;
  return static_cast<double>(next_unit(s, i));
}

double strlen(std::string_view s) { return static_cast<double>(to_units(s).size()); }

namespace {

// ASCII-only case mapping, with POV-Ray's warning when anything else is in the string.
Result<std::string> map_ascii_case(std::string_view s, char (*map)(char), const char* name) {
  std::string out(s);
  bool non_ascii = false;
  for (char& c : out) {
    if (static_cast<unsigned char>(c) > 127)
      non_ascii = true;
    else
      c = map(c);
  }
  std::string warning;
  if (non_ascii)
    warning = fmt::format("{}() changes ASCII letters only; the string has other characters", name);
  return {out, {}, warning};
}

}  // namespace

Result<std::string> strupr(std::string_view s) {
  return map_ascii_case(
      s, [](char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }, "strupr");
}

Result<std::string> strlwr(std::string_view s) {
  return map_ascii_case(
      s, [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }, "strlwr");
}

Result<std::string> substr(std::string_view s, double position, double length) {
  const std::u16string units = to_units(s);
  const std::int64_t p = to_int(position), l = to_int(length);
  if (p + l - 1 > static_cast<std::int64_t>(units.size()) || p < 0 || l < 0)
    return Result<std::string>::failure(fmt::format(
        "substr(): {} characters from position {} do not fit in a string of {}", l, p, units.size()));
  if (p == 0) return {std::string{}, {}, {}};  // see the header: POV-Ray reads a 0 before the string
  return {from_units(std::u16string_view(units).substr(static_cast<size_t>(p - 1), static_cast<size_t>(l))),
          {},
          {}};
}

double strcmp(std::string_view a, std::string_view b) {
  const std::u16string ua = to_units(a), ub = to_units(b);
  for (size_t i = 0;; ++i) {
    const int ca = i < ua.size() ? ua[i] : 0;
    const int cb = i < ub.size() ? ub[i] : 0;
    if (ca != cb || ca == 0) return static_cast<double>(ca - cb);
  }
}

std::string to_c_string(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const char16_t u = next_unit(s, i);
    out += u > 127 ? ' ' : static_cast<char>(u);
  }
  return out;
}

double val(std::string_view s) {
  const std::string c = to_c_string(s);
  return std::strtod(c.c_str(), nullptr);
}

namespace {
constexpr size_t kDatetimeBuffer = 200;  // POV-Ray's strftime buffer, and its longest format
}  // namespace

Result<std::string> datetime(double days, std::optional<std::string_view> format) {
  const std::string fmt_text = format ? to_c_string(*format) : std::string("%Y-%m-%d %H:%M:%SZ");
  if (fmt_text.empty()) return Result<std::string>::failure("datetime(): the format string is empty");
  if (fmt_text.size() > kDatetimeBuffer)
    return Result<std::string>::failure(
        fmt::format("datetime(): the format string is longer than {} characters", kDatetimeBuffer));
  // POV-Ray's rounding, operation for operation: days since 1970, then * 24 * 60 * 60 + 0.5.
  const double seconds = std::floor((days + (365 * 30 + 7)) * 24 * 60 * 60 + 0.5);
  Result<std::tm> t = broken_down_time(to_int64(seconds));
  if (!t.ok()) return Result<std::string>::failure(t.error);
  char buffer[kDatetimeBuffer];
  const size_t n = std::strftime(buffer, kDatetimeBuffer, fmt_text.c_str(), &t.value);
  if (n == 0 || n == kDatetimeBuffer)
    return Result<std::string>::failure(
        "datetime(): the format has an invalid code, or the result is empty or too long");
  return {std::string(buffer, n), {}, {}};
}

double now() {
  using namespace std::chrono;
  const auto since_1970 = duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
  const std::int64_t since_2000 = since_1970 - std::int64_t{946684800} * 1000000;
  return static_cast<double>(since_2000) * 1.0e-6 / (24 * 60 * 60);
}

// ---- vectors --------------------------------------------------------------------------------

double vdot(const glm::dvec3& a, const glm::dvec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double vlength(const glm::dvec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

glm::dvec3 vcross(const glm::dvec3& a, const glm::dvec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Result<glm::dvec3> vnormalize(const glm::dvec3& v) {
  if (v.x == 0.0 && v.y == 0.0 && v.z == 0.0)
    return {
        glm::dvec3(0.0), {}, "vnormalize(<0,0,0>): a zero vector has no direction; the result is <0,0,0>"};
  // POV-Ray multiplies by the reciprocal of the length, which rounds unlike dividing by it.
  const double reciprocal = 1.0 / vlength(v);
  return {glm::dvec3(v.x * reciprocal, v.y * reciprocal, v.z * reciprocal), {}, {}};
}

glm::dvec3 vrotate(const glm::dvec3& point, const glm::dvec3& degrees) {
  return transform_point(point, rotation_matrix(degrees));
}

glm::dvec3 vaxis_rotate(const glm::dvec3& point, const glm::dvec3& axis, double degrees) {
  return transform_point(point, axis_rotation_matrix(axis, degrees * kPiOver180));
}

glm::dvec3 vturbulence(double lambda, double omega, double octaves, const glm::dvec3& point) {
  const int clamped_octaves = std::clamp(to_int(octaves), 1, 10);  // POV-Ray's bounds, against overflow
  trace::TurbulenceParams params;
  params.lambda = static_cast<float>(lambda);
  params.omega = static_cast<float>(omega);
  params.octaves = clamped_octaves;
  return trace::dturbulence(point, params);
}

}  // namespace povc::lower::builtins
