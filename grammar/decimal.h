// Reading a number's text as a double. Scene numbers are nearly all short decimals such as
// `-84.729` or `0.5`: those take Clinger's fast path, which is exact. When the digits, read as an
// integer m, are below 2^53 and the power of ten p has |p| <= 22, both m and 10^|p| are doubles
// exactly, so the one product or quotient m * 10^p, rounded once by the hardware, is the
// correctly rounded value, as std::from_chars gives. Anything else goes to std::from_chars.
#pragma once

#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace povc::grammar {

namespace detail {

inline constexpr double kPowersOfTen[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The fast path on `digits [. digits] [(e|E) [+|-] digits]`, or `. digits ...`; false when the
// text is anything else or needs more than the fast path can do exactly.
inline bool read_short_decimal(std::string_view text, double& value) {
  const char* p = text.data();
  const char* const end = p + text.size();
  auto digit = [](char c) { return static_cast<unsigned>(c - '0') < 10; };
  // Every digit goes into m, leading zeros too: at most 19 cannot overflow 64 bits.
  uint64_t m = 0;
  const char* const first = p;
  for (; p < end && digit(*p); ++p) m = m * 10 + static_cast<uint64_t>(*p - '0');
  int count = static_cast<int>(p - first);
  int scale = 0;  // the power of ten m is to be multiplied by
  if (p < end && *p == '.') {
    const char* const fraction = ++p;
    for (; p < end && digit(*p); ++p) m = m * 10 + static_cast<uint64_t>(*p - '0');
    scale = -static_cast<int>(p - fraction);
    count -= scale;
  }
  if (count == 0 || count > 19 || m > (uint64_t{1} << 53)) return false;  // m must be a double exactly
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative = false;
    if (p < end && (*p == '+' || *p == '-')) negative = *p++ == '-';
    if (p == end) return false;
    int e = 0;
    for (; p < end && digit(*p); ++p) {
      if (e > 1000) return false;
      e = e * 10 + (*p - '0');
    }
    scale += negative ? -e : e;
  }
  if (p != end) return false;
  if (m == 0) {
    value = 0.0;
    return true;
  }
  if (scale < -22 || scale > 22) return false;
  const double dm = static_cast<double>(m);
  value = scale < 0 ? dm / kPowersOfTen[-scale] : dm * kPowersOfTen[scale];
  return true;
}

}  // namespace detail

// A number's text to its nearest double, as std::from_chars reads it (same value, same errors).
inline std::from_chars_result read_decimal(std::string_view text, double& value) {
  if (detail::read_short_decimal(text, value)) return {text.data() + text.size(), std::errc()};
  return std::from_chars(text.data(), text.data() + text.size(), value);
}

}  // namespace povc::grammar
