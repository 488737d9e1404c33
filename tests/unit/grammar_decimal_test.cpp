// grammar/decimal.h against std::from_chars, the reference it must agree with bit for bit.
#include <doctest/doctest.h>

#include <charconv>
#include <cstring>
#include <random>
#include <string>

#include "grammar/decimal.h"

namespace {

double reference(const std::string& text) {
  double v = -1;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  REQUIRE(ec == std::errc());
  REQUIRE(ptr == text.data() + text.size());
  return v;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("decimal: short decimals take the fast path and agree with from_chars") {
  for (const char* text : {"0", "0.5", "1", "84.729", ".5", "5.", "0.1", "0.3", "123456789012345", "1e22",
                           "1e-22", "2.5e+3", "7E-5", "0.000001", "00012.50", "999999999999999"}) {
    const std::string s(text);
    double fast = -1;
    REQUIRE(povc::grammar::detail::read_short_decimal(s, fast));
    CHECK_MESSAGE(same_bits(fast, reference(s)), s);
  }
}

TEST_CASE("decimal: what the fast path cannot do exactly goes to from_chars, with the same result") {
  // Digits past 2^53 (or past 19 of them), powers of ten past 22, and huge or tiny exponents.
  for (const char* text :
       {"12345678901234567", "9007199254740993", "00000000000000000001", "0.1234567890123456789", "1e23",
        "1e-23", "123e300", "4.9e-324", "1e400", "17976931348623157e292", "1.0000000000000000000001"}) {
    double fast = -1;
    CHECK_FALSE(povc::grammar::detail::read_short_decimal(text, fast));
    double v = -1, ref = -2;
    const auto a = povc::grammar::read_decimal(text, v);
    const std::string s(text);
    const auto b = std::from_chars(s.data(), s.data() + s.size(), ref);
    CHECK(a.ec == b.ec);
    if (a.ec == std::errc()) CHECK_MESSAGE(same_bits(v, ref), s);
  }
}

TEST_CASE("decimal: text that is not a plain decimal is not read by the fast path") {
  for (const char* text : {"", ".", "e5", "1e", "1e+", "1.2.3", "1x", "+1", "-1", "1 "}) {
    double v = 0;
    CHECK_FALSE(povc::grammar::detail::read_short_decimal(text, v));
  }
}

TEST_CASE("decimal: 200,000 random decimals of up to 15 digits read as from_chars reads them") {
  std::mt19937_64 rng(20261213);
  int fast_taken = 0;
  for (int i = 0; i < 200000; ++i) {
    const int int_digits = static_cast<int>(rng() % 9), frac_digits = static_cast<int>(rng() % 9);
    std::string s;
    for (int k = 0; k < int_digits; ++k) s += static_cast<char>('0' + rng() % 10);
    if (frac_digits > 0 || int_digits == 0) {
      s += '.';
      for (int k = 0; k < std::max(frac_digits, 1); ++k) s += static_cast<char>('0' + rng() % 10);
    }
    if (rng() % 4 == 0) {
      s += 'e';
      s += std::to_string(static_cast<int>(rng() % 41) - 20);
    }
    double v = -1;
    const auto r = povc::grammar::read_decimal(s, v);
    REQUIRE(r.ec == std::errc());
    REQUIRE_MESSAGE(same_bits(v, reference(s)), s);
    double ignored;
    fast_taken += povc::grammar::detail::read_short_decimal(s, ignored) ? 1 : 0;
  }
  CHECK(fast_taken > 150000);  // the path is really taken, not only the fallback
}
