// lower/builtins: POV-Ray 3.7's built-in functions. Every expected string below is what POV-Ray
// 3.7.0.10 printed for the scene quoted beside it (run as `povray +Iscene.pov -D`, printing with
// #write to a file: #debug drops lines when it prints thousands), unless the comment says it is
// a hand computation. Scenes start `#version 3.7; global_settings { assumed_gamma 1 }`.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lower/builtins.h"
#include "trace/noise.h"

namespace b = povc::lower::builtins;

namespace {

// Prints as the scenes print: str(X, 0, 20) shows every digit that tells doubles near 1 apart.
std::string digits20(double x) { return b::str(x, 0, 20); }
std::string digits25(const glm::dvec3& v) { return b::vstr(3, {v.x, v.y, v.z, 0, 0}, 3, " ", 0, 25).value; }

double nan_from_fmod() {  // POV-Ray's mod(1, 0): a NaN with the sign bit set, printed "-nan"
  volatile double zero = 0.0;
  return std::fmod(1.0, zero);
}

double infinity() { return std::numeric_limits<double>::infinity(); }

}  // namespace

// ---- rand -----------------------------------------------------------------------------------

TEST_CASE("builtins rand: seed(0) and seed(1) give POV-Ray's first values") {
  // #declare S = seed(0); then five times #write(F, str(rand(S), 0, 20), "\n"); then seed(1).
  b::RandomStream zero(0);
  for (const char* expected : {"0.00000287429429657624", "0.46656368450880136844", "0.24907022883395438240",
                               "0.96587604213642797024", "0.63650403303012814682"})
    CHECK(digits20(zero.next()) == expected);
  b::RandomStream one(1);
  CHECK(digits20(one.next()) == "0.42199287526821549488");
  CHECK(digits20(one.next()) == "0.48712119820693533523");
}

TEST_CASE("builtins rand: fractional, negative and huge seeds") {
  // #macro T(V) #declare S = seed(V); str(rand(S),0,20) twice #end, for each seed below.
  struct Case {
    double seed;
    const char *first, *second;
  };
  const Case cases[] = {
      {2.7, "0.84398287624213441660", "0.50767871190506930201"},   // as seed(2): truncated
      {-2.7, "0.15602287257928934561", "0.42544865711253337937"},  // as seed(-2)
      {-0.5, "0.00000287429429657624", "0.46656368450880136844"},  // as seed(0)
      {-5, "0.89005287012319378448", "0.36377611601813142350"},
      {2147483647, "0.07801287343679295938", "0.94600617092708272349"},
      {2147483648.0, "0.50000287441071189498", "0.96656368462521669027"},  // out of int: INT_MIN
      {1e10, "0.50000287441071189498", "0.96656368462521669027"},
      {-1e20, "0.50000287441071189498", "0.96656368462521669027"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.seed);
    b::RandomStream s(c.seed);
    CHECK(digits20(s.next()) == c.first);
    CHECK(digits20(s.next()) == c.second);
  }
}

TEST_CASE("builtins rand: five thousand values of two streams agree with POV-Ray") {
  // #declare A = seed(7); #declare C = seed(-123456789); then 5000 times
  // #write (F, str(rand(A),0,20), " ", str(rand(C),0,20), "\n"). All 10,000 values agreed when
  // compared by script; the test keeps the first and last lines.
  b::RandomStream a(7), c(-123456789);
  std::vector<std::string> lines;
  for (int i = 0; i < 5000; ++i) {
    const std::string x = digits20(a.next());
    lines.push_back(x + " " + digits20(c.next()));
  }
  CHECK(lines[0] == "0.95393288064606784893 0.50178587075830105579");
  CHECK(lines[1] == "0.61046628039573935798 0.83615946253672224220");
  CHECK(lines[4999] == "0.53277533490508222069 0.46956308266836288556");
}

TEST_CASE("builtins rand: the state update by hand") {
  // Hand computation: 0 * 1812433253 + 12345 = 12345, and 12345 / (2^32 - 1).
  b::RandomStream s(0);
  CHECK(s.next() == 12345.0 / 4294967295.0);
  CHECK(s.state() == 12345u);
  // seed(1595832142) then str(rand(S),0,20) printed 1.00000000000000000000: the seed, found by
  // hand as (2^32 - 1 - 12345) / 1812433253 mod 2^32, makes the state 2^32 - 1, so rand() can be 1.
  b::RandomStream top(1595832142);
  CHECK(top.next() == 1.0);
}

TEST_CASE("builtins rand: seed() numbers the streams, rand() draws from one") {
  // #declare A = seed(7); #declare B = seed(7); #declare C = seed(-123456789); then
  // str(A,0,6), str(B,0,6), str(C,0,6) printed 0.000000 1.000000 2.000000. rand(5) with no such
  // stream: "Illegal random number generator.". Then str(rand(0.9),0,20), rand(-0.9), rand(1),
  // rand(2) printed the four values below: 0.9 and -0.9 both name stream 0.
  b::RandomStreams streams;
  CHECK(streams.seed(7) == 0);
  CHECK(streams.seed(7) == 1);
  CHECK(streams.seed(-123456789) == 2);
  CHECK(digits20(streams.rand(0.9).value) == "0.95393288064606784893");
  CHECK(digits20(streams.rand(-0.9).value) == "0.61046628039573935798");  // the same stream, next
  CHECK(digits20(streams.rand(1).value) == "0.95393288064606784893");     // its own state
  CHECK(digits20(streams.rand(2).value) == "0.50178587075830105579");
  CHECK_FALSE(streams.rand(3).ok());
  CHECK_FALSE(streams.rand(-1).ok());
}

// ---- str and vstr ---------------------------------------------------------------------------

TEST_CASE("builtins str: padding, precision and rounding") {
  // #macro T(A,L,P) #write (F, "[", str(A,L,P), "]\n") #end, then T(...) for each row.
  struct Case {
    double value, width, precision;
    const char* expected;
  };
  const Case cases[] = {
      {3.14159, 0, 2, "3.14"},
      {3.14159, 10, 2, "      3.14"},
      {3.14159, -10, 2, "0000003.14"},
      {-3.14159, -10, 2, "-000003.14"},  // zeros after the sign
      {-3.14159, 10, 2, "     -3.14"},
      {3.14159, 0, -1, "3.141590"},  // P < 0: printf's default 6
      {-3.14159, -10, -1, "-03.141590"},
      {0.5, 0, 0, "0"},  // halves round to even, as printf does
      {1.5, 0, 0, "2"},
      {2.5, 0, 0, "2"},
      {-0.5, 0, 0, "-0"},
      {0.375, 0, 2, "0.38"},
      {2.675, 0, 2, "2.67"},       // 2.675 is 2.67499999... in binary
      {3.7, 2.9, 1.9, "3.7"},      // L and P truncated
      {3.7, 0, -0.5, "4"},         // P = -0.5 truncates to 0, not to the default
      {3.7, 0, -1.5, "3.700000"},  // -1.5 truncates to -1: the default
      {3.7, -0.5, 2, "3.70"},
      {-1, -5, 0, "-0001"},
      {-1, -2, 0, "-1"},
      {42, 1, 0, "42"},
      {-0.0, 0, 2, "-0.00"},
      {123456789012345678.0, 0, 0, "123456789012345680"},
      {1e20, 0, 2, "100000000000000000000.00"},
      {3.7, 0, 25, "3.7000000000000001776356839"},
      {0.1, 0, 20, "0.10000000000000000555"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.value);
    CAPTURE(c.width);
    CAPTURE(c.precision);
    CHECK(b::str(c.value, c.width, c.precision) == c.expected);
  }
}

TEST_CASE("builtins str: past 254 characters %g, then <invalid>") {
  // T(...) as above. 1e250 is 9.99...e249 in binary: with P = 0 its 250 digits fit; with P = 4
  // it would need 255 characters.
  CHECK(b::str(1e250, 0, 0).size() == 250);
  CHECK(b::str(1e250, 0, 0).substr(0, 20) == "99999999999999992109");
  CHECK(b::str(1e250, 0, 4) == "1e+250");
  CHECK(b::str(1e300, 0, 0) == "1e+300");
  CHECK(b::str(1e300, 0, -1) == "1e+300");
  CHECK(b::str(1e300, 10, 2) == "    1e+300");
  CHECK(b::str(1e300, -10, 2) == "00001e+300");
  CHECK(b::str(1e300, 0, 300) == "<invalid>");  // %.300g of 1e300 is too long as well
  CHECK(b::str(0.1, 0, 252).size() == 254);     // 254 characters: still %f
  CHECK(b::str(0.1, 0, 253) == "0.1000000000000000055511151231257827021181583404541015625");
  CHECK(b::str(0.1, 0, 1000) == "0.1000000000000000055511151231257827021181583404541015625");
  CHECK(b::str(0.1, 253, 253).size() == 253);  // %253.253g: the exact digits, padded
  CHECK(b::str(3, 254, 0).size() == 254);
  CHECK(b::str(3, 255, 0) == "<invalid>");
  CHECK(b::str(3, 1000, 0) == "<invalid>");
  CHECK(b::str(3, -1000, 0) == "<invalid>");
  CHECK(b::str(3, 1e10, 2) == "<invalid>");  // L out of int's range
  CHECK(b::str(3, 0, 1e10) == "3.000000");   // P out of int's range: negative, the default
  CHECK(b::str(3, 0, -1e10) == "3.000000");
}

TEST_CASE("builtins str: infinities and NaN") {
  // T(1e308*10,0,0) T(-1e308*10,0,0) T(1e308*10,10,2) T(1e308*10,-10,2): zero padding is ignored;
  // T((1e308*10)-(1e308*10),0,2) is x86's default NaN, sign bit set; T(-(...),-10,2) clears it.
  CHECK(b::str(infinity(), 0, 0) == "inf");
  CHECK(b::str(-infinity(), 0, 0) == "-inf");
  CHECK(b::str(infinity(), 10, 2) == "       inf");
  CHECK(b::str(infinity(), -10, 2) == "       inf");
  CHECK(b::str(nan_from_fmod(), 0, 2) == "-nan");
  CHECK(b::str(-nan_from_fmod(), -10, 2) == "       nan");
}

TEST_CASE("builtins vstr: component count, promotion, padding") {
  // #macro V(N,A,S,L,P) #write (F, "[", vstr(N,A,S,L,P), "]\n") #end, then each row.
  const std::array<double, 5> v123{1, 2, 3, 0, 0};
  CHECK(b::vstr(3, v123, 3, ",", 0, 2).value == "1.00,2.00,3.00");
  CHECK(b::vstr(1, v123, 3, ",", 0, 2).value == "1.00,2.00");  // N below 2: 2
  CHECK(b::vstr(-3, v123, 3, ",", 0, 2).value == "1.00,2.00");
  CHECK(b::vstr(2.9, v123, 3, ",", 0, 2).value == "1.00,2.00");  // truncated
  CHECK(b::vstr(4, v123, 3, ",", 0, 2).value == "1.00,2.00,3.00,0.00");
  CHECK(b::vstr(6, v123, 3, ",", 0, 2).value == "1.00,2.00,3.00,0.00,0.00");  // N above 5: 5
  CHECK(b::vstr(1e10, v123, 3, ",", 0, 2).value == "1.00,2.00");              // to_int: INT_MIN, so 2
  // V(5,<1,2>,",",0,2): a 2-vector's missing components are 0.
  CHECK(b::vstr(5, {1, 2, 0, 0, 0}, 2, ",", 0, 2).value == "1.00,2.00,0.00,0.00,0.00");
  // V(3,7,"|",0,1): a float is <7,0,0>, not <7,7,7>. The unused slots may hold anything.
  CHECK(b::vstr(3, {7, 7, 7, 7, 7}, 1, "|", 0, 1).value == "7.0|0.0|0.0");
  CHECK(b::vstr(5, {1, 2, 3, 4, 5}, 5, ", ", -6, 2).value == "001.00, 002.00, 003.00, 004.00, 005.00");
  CHECK(b::vstr(5, {1, 2, 3, 4, 0}, 4, ", ", 6, -1).value ==
        "1.000000, 2.000000, 3.000000, 4.000000, 0.000000");
  CHECK(b::vstr(3, v123, 3, "", 0, 0).value == "123");
  CHECK(b::vstr(3, {-1, 2, -3, 0, 0}, 3, ",", -5, 1).value == "-01.0,002.0,-03.0");
  // V(2,<1e308*10,(1e308*10)-(1e308*10),3>,",",-6,-1)
  CHECK(b::vstr(2, {infinity(), nan_from_fmod(), 3, 0, 0}, 3, ",", -6, -1).value == "   inf,  -nan");
}

TEST_CASE("builtins vstr: no %g fallback; POV-Ray's 767-character limit") {
  // V(3,<1e300,2,3>,",",0,0): the full 301 digits, where str() would switch to %g.
  const auto big = b::vstr(3, {1e300, 2, 3, 0, 0}, 3, ",", 0, 0);
  REQUIRE(big.ok());
  CHECK(big.value.size() == 301 + 4);
  CHECK(big.value.substr(0, 20) == "10000000000000000525");
  // V(2,<1,2,3>,",",767,0) printed 1535 characters; 768 made POV-Ray abort ("buffer overflow
  // detected"), as did L = 1000, L = -1000 and P = 1000.
  CHECK(b::vstr(2, {1, 2, 3, 0, 0}, 3, ",", 767, 0).value.size() == 1535);
  CHECK_FALSE(b::vstr(2, {1, 2, 3, 0, 0}, 3, ",", 768, 0).ok());
  CHECK_FALSE(b::vstr(2, {1, 2, 3, 0, 0}, 3, ",", -1000, 0).ok());
  CHECK_FALSE(b::vstr(2, {0.1, 2, 3, 0, 0}, 3, ",", 0, 1000).ok());
  // V(2,<1e300,2,3>,",",0,300): 602 + 1 + 302 characters, each component under 768.
  CHECK(b::vstr(2, {1e300, 2, 3, 0, 0}, 3, ",", 0, 300).value.size() == 905);
  // V(2,<1,2,3>,",",1e10,0) and -1e10: L is INT_MIN, printf fails, the components are empty.
  CHECK(b::vstr(2, {1, 2, 3, 0, 0}, 3, ",", 1e10, 0).value == ",");
  CHECK(b::vstr(2, {1, 2, 3, 0, 0}, 3, ",", -1e10, 0).value == ",");
}

// ---- strings --------------------------------------------------------------------------------

TEST_CASE("builtins chr, asc, strlen") {
  // #macro N(X) #write (F, "[", str(X,0,15), "]\n") #end; W(S) writes a string likewise.
  CHECK(b::chr(65).value == "A");
  CHECK(b::chr(65.9).value == "A");        // truncated
  CHECK(b::chr(-0.5).value.empty());       // truncates to 0
  CHECK(b::strlen(b::chr(0).value) == 0);  // N(strlen(chr(0))): a NUL ends the string
  CHECK(b::strlen(b::chr(256).value) == 1);
  CHECK(b::asc(b::chr(300).value) == 300);  // N(asc(chr(300))): strings hold 16-bit units
  CHECK(b::asc(b::chr(65535).value) == 65535);
  CHECK(b::asc(b::chr(0xD800).value) == 0xD800);  // hand: a lone surrogate survives the round trip
  CHECK(b::asc("ABC") == 65);
  CHECK(b::asc("") == 0);
  CHECK(b::strlen("hello") == 5);
  CHECK(b::strlen(b::chr(200).value + "x") == 2);  // hand: code points, not UTF-8 bytes
  // chr(-1), chr(65536), chr(1e10): "Value -1 cannot be used in chr(...)", ... "Value -2147483648".
  for (double bad : {-1.0, 65536.0, 1e10}) {
    CAPTURE(bad);
    CHECK_FALSE(b::chr(bad).ok());
  }
  CHECK(b::chr(1e10).error.find("-2147483648") != std::string::npos);
}

TEST_CASE("builtins strupr, strlwr: ASCII only, warning otherwise") {
  // W(strupr("Hello wOrld 123")) W(strlwr("Hello WORLD 123")); N(asc(strupr(chr(228)))) is 228
  // with "Non-ASCII charcater in string, strupr may not work as expected."
  const auto upper = b::strupr("Hello wOrld 123");
  CHECK(upper.value == "HELLO WORLD 123");
  CHECK(upper.warning.empty());
  CHECK(b::strlwr("Hello WORLD 123").value == "hello world 123");
  const auto umlaut = b::strupr(b::chr(228).value + "a");
  CHECK(b::asc(umlaut.value) == 228);
  CHECK(b::substr(umlaut.value, 2, 1).value == "A");
  CHECK_FALSE(umlaut.warning.empty());
  CHECK_FALSE(b::strlwr(b::chr(196).value).warning.empty());
}

TEST_CASE("builtins substr: positions, lengths and the error condition") {
  // W(substr("Hello",1,3)) ... as listed; substr("Hello",7,0) stopped POV-Ray with
  // "Illegal parameters in substr." (P + L - 1 > strlen, or P < 0, or L < 0).
  CHECK(b::substr("Hello", 1, 3).value == "Hel");
  CHECK(b::substr("Hello", 2, 4).value == "ello");
  CHECK(b::substr("Hello", 5, 1).value == "o");
  CHECK(b::substr("Hello", 1, 0).value.empty());
  CHECK(b::substr("Hello", 2.7, 2.7).value == "el");
  CHECK(b::substr("Hello", 6, 0).value.empty());  // P + L - 1 = 5: allowed
  CHECK(b::substr("Hello", 0, 2).value.empty());  // P = 0 passes; POV-Ray printed ""
  CHECK_FALSE(b::substr("Hello", 7, 0).ok());
  CHECK_FALSE(b::substr("Hello", 2, 5).ok());
  CHECK_FALSE(b::substr("Hello", -1, 1).ok());
  CHECK_FALSE(b::substr("Hello", 1, -1).ok());
  CHECK(b::substr(b::chr(300).value + "ab", 2, 1).value == "a");  // hand: counted in code points
}

TEST_CASE("builtins strcmp: the difference of the first differing units") {
  // N(strcmp("abc","abd")) ... as listed.
  CHECK(b::strcmp("abc", "abd") == -1);
  CHECK(b::strcmp("abd", "abc") == 1);
  CHECK(b::strcmp("abc", "abc") == 0);
  CHECK(b::strcmp("a", "abc") == -98);
  CHECK(b::strcmp("abc", "a") == 98);
  CHECK(b::strcmp("a", "z") == -25);
  CHECK(b::strcmp("A", "a") == -32);
  CHECK(b::strcmp("", "xyz") == -120);
  CHECK(b::strcmp(b::chr(300).value, b::chr(44).value) == 256);  // N(strcmp(chr(300),chr(44)))
  CHECK(b::strcmp(b::chr(200).value, "a") == 103);
}

TEST_CASE("builtins val: C's atof") {
  // N(val("12abc")) ... as listed.
  struct Case {
    const char* text;
    double expected;
  };
  const Case cases[] = {{"12abc", 12}, {"  3", 3},   {"1e3", 1000}, {"", 0},    {"-.5", -0.5},
                        {"abc", 0},    {"0x10", 16}, {"+7", 7},     {"3.", 3},  {".", 0},
                        {"1e", 1},     {"1e+", 1},   {"  -  3", 0}, {"1,5", 1}, {" \t 2.5e-1x", 0.25}};
  for (const Case& c : cases) {
    CAPTURE(c.text);
    CHECK(b::val(c.text) == c.expected);
  }
  CHECK(b::str(b::val("1e400"), 0, 2) == "inf");
  CHECK(b::str(b::val("inf"), 0, 2) == "inf");
  CHECK(b::str(b::val("nan"), 0, 2) == "nan");
  CHECK(b::val(b::chr(200).value + "5") == 5);  // hand: the code point above 127 is a blank to C
}

TEST_CASE("builtins to_c_string: code points above 127 become blanks") {
  // #write (F, "[", chr(200), chr(300), concat("a",chr(0),"b"), "]\n") wrote "[  ab]".
  CHECK(b::to_c_string(b::chr(200).value + b::chr(300).value + "ab") == "  ab");
}

TEST_CASE("builtins datetime: default format, rounding, strftime codes") {
  // W(datetime(X)) / W(datetime(X, FMT)) for each row.
  CHECK(b::datetime(0).value == "2000-01-01 00:00:00Z");
  CHECK(b::datetime(0.5).value == "2000-01-01 12:00:00Z");
  CHECK(b::datetime(-1).value == "1999-12-31 00:00:00Z");
  CHECK(b::datetime(0, "%Y-%m-%d %H:%M:%S").value == "2000-01-01 00:00:00");
  CHECK(b::datetime(1.5, "%j %A %B %p %Z %z %%").value == "002 Sunday January PM   %");  // %Z, %z empty
  CHECK(b::datetime(8000.25, "%c").value == "Fri Nov 26 06:00:00 2021");
  CHECK(b::datetime(0.999999999).value == "2000-01-02 00:00:00Z");
  CHECK(b::datetime(-100000).value == "1726-03-18 00:00:00Z");
  CHECK(b::datetime(1e6).value == "4737-11-28 00:00:00Z");
  CHECK(b::datetime(0, "%Q").value == "%Q");  // glibc keeps an unknown code
  CHECK(b::datetime(0, "%Y" + b::chr(200).value).value == "2000 ");
  // D(X) = W(datetime(X/86400, "%Y-%m-%d %H:%M:%S")): seconds round as
  // floor((F + 10957) * 24 * 60 * 60 + 0.5) rounds them, so 2.5 s gives 2 but 0.4999999 s gives 1.
  struct Case {
    double seconds;
    const char* expected;
  };
  const Case cases[] = {{0.4, "2000-01-01 00:00:00"},        {0.5, "2000-01-01 00:00:01"},
                        {1.5, "2000-01-01 00:00:02"},        {2.5, "2000-01-01 00:00:02"},
                        {-0.5, "2000-01-01 00:00:00"},       {-0.6, "1999-12-31 23:59:59"},
                        {-1.5, "1999-12-31 23:59:59"},       {-1.6, "1999-12-31 23:59:58"},
                        {0.49999, "2000-01-01 00:00:00"},    {0.4999999, "2000-01-01 00:00:01"},
                        {-0.4999999, "2000-01-01 00:00:00"}, {-0.50001, "1999-12-31 23:59:59"}};
  for (const Case& c : cases) {
    CAPTURE(c.seconds);
    CHECK(b::datetime(c.seconds / 86400, "%Y-%m-%d %H:%M:%S").value == c.expected);
  }
}

TEST_CASE("builtins datetime: errors and the overflowing conversion") {
  // W(datetime(-219000)) printed 1400-05-26; -219150, 3e6, 1e12, -1e12 and 2e11 stopped POV-Ray
  // with "Year is out of valid range: 1400..9999".
  CHECK(b::datetime(-219000).value == "1400-05-26 00:00:00Z");
  CHECK(b::datetime(2920000).value == "9994-09-09 00:00:00Z");
  for (double bad : {-219150.0, 3e6, 1e12, -1e12, 2e11, 7.5e13}) {
    CAPTURE(bad);
    CHECK_FALSE(b::datetime(bad).ok());
  }
  // W(datetime(0/0)) (0/0 is +inf in POV-Ray), datetime(1e15) and datetime(1e17): the seconds
  // overflow the 64-bit conversion, and POV-Ray printed the Unix epoch.
  CHECK(b::datetime(infinity()).value == "1970-01-01 00:00:00Z");
  CHECK(b::datetime(1e15).value == "1970-01-01 00:00:00Z");
  CHECK(b::datetime(1e17, "%Y-%m-%d %H:%M:%S %j %a").value == "1970-01-01 00:00:00 001 Thu");
  // datetime(0, "") : "Empty format string."; "%Z" alone: an empty result, "Invalid formatting
  // code in format string, or resulting string too long."
  CHECK_FALSE(b::datetime(0, "").ok());
  CHECK_FALSE(b::datetime(0, "%Z").ok());
  // concat("%Y", 195 x's) (197 characters) printed 199; with 198 x's the 202-character result was
  // too long; with 199 x's the 201-character format was "Format string too long."
  CHECK(b::datetime(0, "%Y" + std::string(195, 'x')).value.size() == 199);
  CHECK_FALSE(b::datetime(0, "%Y" + std::string(198, 'x')).ok());
  CHECK(b::datetime(0, "%Y" + std::string(199, 'x')).error.find("200") != std::string::npos);
}

TEST_CASE("builtins now: days since 2000-01-01 UTC") {
  // Hand computation: 946684800 s from 1970 to 2000; the value lies between two clock readings.
  using namespace std::chrono;
  const auto days_now = [] {
    return (duration<double>(system_clock::now().time_since_epoch()).count() - 946684800.0) / 86400.0;
  };
  const double before = days_now();
  const double n = b::now();
  const double after = days_now();
  CHECK(n >= before - 1e-9);  // a microsecond is 1.2e-11 days
  CHECK(n <= after + 1e-9);
}

// ---- numbers --------------------------------------------------------------------------------

TEST_CASE("builtins epsilon: truth and comparisons") {
  // N((1=1+1e-11)) ... ; #write of each relation in parentheses.
  CHECK(b::equal(1, 1 + 1e-11));
  CHECK_FALSE(b::equal(1, 1 + 1e-9));
  CHECK_FALSE(b::not_equal(1, 1 + 1e-11));
  CHECK(b::less(1, 1 + 1e-11));  // < and > are exact
  CHECK(b::greater(1 + 1e-11, 1));
  CHECK(b::less_equal(1, 1 - 1e-11));
  CHECK(b::greater_equal(1, 1 + 1e-11));
  CHECK_FALSE(b::is_true(1e-11));  // (1e-11 ? 1 : 0) was 0
  CHECK_FALSE(b::is_true(1e-10));  // (1e-10 ? 1 : 0) was 0
  CHECK(b::is_true(1.0000001e-10));
  CHECK(b::equal(0, 1e-10));
  CHECK_FALSE(b::equal(0, 1.0000001e-10));
  // #declare NAN = mod(1,0): (NAN ? 1 : 0) 0, (NAN = 1) 1, (NAN = NAN) 1.
  CHECK_FALSE(b::is_true(nan_from_fmod()));
  CHECK(b::equal(nan_from_fmod(), 1));
}

TEST_CASE("builtins to_int, int, div, bitwise") {
  // N(int(3e9)) ... as listed.
  CHECK(b::int_part(3e9) == -2147483648.0);
  CHECK(b::int_part(-3e9) == -2147483648.0);
  CHECK(b::int_part(-2.7) == -2);
  CHECK(b::int_part(nan_from_fmod()) == -2147483648.0);
  CHECK(b::str(b::int_part(-0.5), 0, 2) == "0.00");  // not -0
  CHECK(b::div(1, 0) == -2147483648.0);
  CHECK(b::div(-7, 2) == -3);
  CHECK(b::div(7.5, 2) == 3);
  CHECK(b::div(-7.9, 2) == -3);
  CHECK(b::div(7, 0.3) == 23);
  CHECK(b::div(3e9, 1) == -2147483648.0);
  const std::vector<double> minus_one_255{-1, 255}, big{3e9, 0}, frac{5.9, 3}, one{7}, four{1, 2, 4, 8};
  CHECK(b::bitwise_and(minus_one_255) == 255);
  CHECK(b::bitwise_or(big) == -2147483648.0);
  CHECK(b::bitwise_xor(frac) == 6);
  CHECK(b::bitwise_and(one) == 7);
  CHECK(b::bitwise_or(four) == 15);
  const std::vector<double> negatives{-5.5, -1};
  CHECK(b::bitwise_and(negatives) == -5);
}

TEST_CASE("builtins mod, pow, select, max, min") {
  // N(mod(-7,3)) ... as listed.
  CHECK(b::mod(-7, 3) == -1);
  CHECK(b::mod(7, -3) == 1);
  CHECK(b::mod(-7.5, 2) == -1.5);
  CHECK(b::str(b::mod(1, 0), 0, 2) == "-nan");
  CHECK(b::str(b::pow(-8, 1.0 / 3).value, 0, 2) == "-nan");
  CHECK(b::pow(-8, 3).value == -512);
  CHECK(b::str(b::pow(0, -1).value, 0, 2) == "inf");
  CHECK_FALSE(b::pow(0, 0).ok());  // "Domain error."
  CHECK(b::select(-1, 10, 20) == 10);
  CHECK(b::select(0, 10, 20) == 20);
  CHECK(b::select(-1e-20, 10, 20, 30) == 10);  // no epsilon
  CHECK(b::select(0, 10, 20, 30) == 20);
  CHECK(b::select(1e-20, 10, 20, 30) == 30);
  CHECK(b::select(nan_from_fmod(), 1, 2, 3) == 3);
  const std::vector<double> a{1, 5, 3}, c{4, 2, 8};
  CHECK(b::max(a) == 5);
  CHECK(b::min(c) == 2);
  const std::vector<double> nan_first{nan_from_fmod(), 1}, nan_second{1, nan_from_fmod()};
  CHECK(std::isnan(b::max(nan_first)));  // N(max(NAN,1)) -nan, N(max(1,NAN)) 1
  CHECK(b::max(nan_second) == 1);
  CHECK(std::isnan(b::min(nan_first)));
  CHECK(b::min(nan_second) == 1);
  const std::vector<double> zeros{-0.0, 0.0};
  CHECK(b::str(b::max(zeros), 0, 2) == "-0.00");  // N(max(-0, 0)): the first of equals
}

TEST_CASE("builtins domain errors and warnings") {
  // Each a scene of its own: sqrt(-2.25) "sqrt of negative number -2.250000", ln(0) "ln of
  // negative number 0.000000", log(-2.5), atan2(0, 1e-10) "Domain error in atan2!", acos(2)
  // "Domain error in acos." (a warning; the value is acos(1)), 1/0 "Divide by zero." (warning).
  CHECK_FALSE(b::sqrt(-2.25).ok());
  CHECK(b::sqrt(-2.25).error.find("-2.25") != std::string::npos);
  CHECK(b::sqrt(2).value == std::sqrt(2.0));
  CHECK_FALSE(b::ln(0).ok());
  CHECK_FALSE(b::log(-2.5).ok());
  CHECK(b::log(1000).value == 3);
  CHECK_FALSE(b::atan2(0, 1e-10).ok());
  CHECK_FALSE(b::atan2(1e-11, 0).ok());
  CHECK(b::str(b::atan2(-0.0, -1).value, 0, 17) == "-3.14159265358979312");
  const auto acos2 = b::acos(2);
  CHECK(acos2.ok());
  CHECK(acos2.value == 0);
  CHECK_FALSE(acos2.warning.empty());
  CHECK(b::str(b::asin(-3).value, 0, 17) == "-1.57079632679489656");
  CHECK(b::str(b::acosh(0.5), 0, 2) == "-nan");
  CHECK(b::str(b::atanh(1), 0, 2) == "inf");
  // N(1/0) N(-1/0) N(0/0): all inf, each with the warning.
  for (double numerator : {1.0, -1.0, 0.0}) {
    const auto q = b::divide(numerator, 0);
    CHECK(q.value == infinity());
    CHECK_FALSE(q.warning.empty());
  }
  CHECK(b::divide(1, -0.0).value == infinity());
}

TEST_CASE("builtins float functions agree with POV-Ray to 25 decimals") {
  // #declare S = seed(42); A = <rand(S)*20-10, ...>, B likewise, G = rand(S)*720-360, then
  // Q(X) = #write(F, str(X,0,25), "\n") of each function below. Over 400 such draws every
  // printed line agreed (compared by script); these are the first draw's.
  b::RandomStream s(42);
  const auto draw = [&] { return s.next() * 20 - 10; };
  glm::dvec3 a, bv;
  a.x = draw(), a.y = draw(), a.z = draw();
  bv.x = draw(), bv.y = draw(), bv.z = draw();
  const double g = s.next() * 720 - 360;
  const auto q = [](double x) { return b::str(x, 0, 25); };
  CHECK(q(b::degrees(g)) == "9220.7485189247981907101348042");
  CHECK(q(b::radians(g)) == "2.8088006223369870184569663");
  CHECK(q(b::sin(g)) == "-0.6527401694634729079069757");
  CHECK(q(b::atan2(a.x, bv.y).value) == "2.4047873636723169354922902");
  CHECK(q(b::ln(b::abs(g)).value) == "5.0809845324797278109940635");
  CHECK(q(b::log(b::abs(g)).value) == "2.2066435450917194494024898");
  CHECK(q(b::pow(b::abs(a.x), bv.x).value) == "0.0273252031731046202134294");
  CHECK(q(b::mod(g, a.y)) == "1.1129251753708819805410712");
  CHECK(q(b::div(g, a.y)) == "-47.0000000000000000000000000");
  CHECK(q(b::acosh(b::abs(g) + 1)) == "5.7803167413111822270366247");
  CHECK(q(b::atanh(a.x / 10.5)) == "0.4548434925302012876713320");
  CHECK(q(b::acos(a.x / 10).value) == "1.1072021289392621756775270");
  CHECK(q(b::atan(g)) == "1.5645826184399151959070196");
}

// ---- vectors --------------------------------------------------------------------------------

TEST_CASE("builtins vectors agree with POV-Ray to 25 decimals") {
  // The draws above, then P(V) = #write(F, vstr(3, V, " ", 0, 25), "\n") of vrotate(A, B*36),
  // vaxis_rotate(A, B, G), vnormalize(A), vcross(A, B), and Q(vdot(A, B)), Q(vlength(A)).
  b::RandomStream s(42);
  const auto draw = [&] { return s.next() * 20 - 10; };
  for (int i = 0; i < 2; ++i) {
    glm::dvec3 a, bv;
    a.x = draw(), a.y = draw(), a.z = draw();
    bv.x = draw(), bv.y = draw(), bv.z = draw();
    const double g = s.next() * 720 - 360;
    if (i == 0) {
      CHECK(digits25(b::vrotate(a, bv * 36.0)) ==
            "-3.1763382113493996428132959 5.9483462662155632827420959 -3.5003161600482068926964985");
      CHECK(digits25(b::vaxis_rotate(a, bv, g)) ==
            "-6.1203916629353551925873944 0.5153584261254575693556035 4.4720658023855666129975361");
      // Dividing by the length instead gives ...8561028... in x: POV-Ray multiplies by 1/length.
      CHECK(digits25(b::vnormalize(a).value) ==
            "0.5885587056058559918270134 -0.4475618746623564181419397 0.6732659343857199107930001");
      CHECK(digits25(b::vcross(a, bv)) ==
            "-7.3475663068320891113671678 -55.1116957038922734568586748 -30.2130535517326350714029104");
      CHECK(b::str(b::vdot(a, bv), 0, 25) == "54.9914449140309713470742281");
      CHECK(b::str(b::vlength(a), 0, 25) == "7.5976418022945484409547134");
    } else {
      CHECK(digits25(b::vrotate(a, bv * 36.0)) ==
            "-8.8884326060907774547104054 -3.2676712024733016725974721 -0.2818505823730648174318958");
      CHECK(digits25(b::vnormalize(a).value) ==
            "0.2486579062282793239901935 -0.1824840314128514662250780 0.9512459324220426948315321");
    }
  }
}

TEST_CASE("builtins vrotate, vaxis_rotate: axes, and the zero cases") {
  // P(vrotate(<0,1,0>, <90,0,0>)) ... : POV-Ray's left-handed rotate takes y to z, x to -z (about
  // y) and x to y (about z); cos(90 degrees) is 6.123234e-17, not 0.
  CHECK(digits25(b::vrotate({0, 1, 0}, {90, 0, 0})) ==
        "0.0000000000000000000000000 0.0000000000000000612323400 1.0000000000000000000000000");
  CHECK(digits25(b::vrotate({1, 0, 0}, {0, 90, 0})) ==
        "0.0000000000000000612323400 0.0000000000000000000000000 -1.0000000000000000000000000");
  CHECK(digits25(b::vrotate({1, 0, 0}, {0, 0, 90})) ==
        "0.0000000000000000612323400 1.0000000000000000000000000 0.0000000000000000000000000");
  CHECK(digits25(b::vaxis_rotate({0, 1, 0}, {1, 0, 0}, 90)) ==
        "0.0000000000000000000000000 0.0000000000000000612323400 1.0000000000000000000000000");
  CHECK(digits25(b::vrotate({1, 2, 3}, {0, 0, 0})) ==
        "1.0000000000000000000000000 2.0000000000000000000000000 3.0000000000000000000000000");
  CHECK(digits25(b::vaxis_rotate({1, 2, 3}, {0, 0, 0}, 30)) == "-nan -nan -nan");  // zero axis
  // N(vlength(vnormalize(<0,0,0>))): 0, with "Normalizing zero-length vector." (a possible error).
  const auto zero = b::vnormalize({0, 0, 0});
  CHECK(zero.value == glm::dvec3(0.0));
  CHECK_FALSE(zero.warning.empty());
}

// ---- noise (trace/noise.h) and vturbulence ----------------------------------------------------

namespace {

// The scene's points: #declare S = seed(99); P = <rand(S)*200-100, ... x3>, the first 20 divided
// by 50 (so they fall in few lattice cells, some negative).
std::vector<glm::dvec3> noise_points(b::RandomStream& s, int count) {
  std::vector<glm::dvec3> points;
  for (int i = 0; i < count; ++i) {
    glm::dvec3 p;
    p.x = s.next() * 200 - 100, p.y = s.next() * 200 - 100, p.z = s.next() * 200 - 100;
    points.push_back(i < 20 ? p / 50.0 : p);
  }
  return points;
}

}  // namespace

TEST_CASE("builtins noise: the three generators agree with POV-Ray's bozo pattern") {
  // global_settings { noise_generator G }, #declare B = function { pattern { bozo } }, then for
  // 300 points #write (F, str(B(P.x, P.y, P.z), 0, 20), "\n"). All 900 values agreed (compared
  // by script); these are points 1, 2, 21 and 22.
  const char* expected[3][4] = {
      {"0.27350676012580421581", "0.60586355061141750067", "0.60042483043639172102",
       "0.67710301747730983202"},
      {"0.40458503034136905629", "0.56739193847726743236", "0.56472774974617956367",
       "0.60228900593522194384"},
      {"0.56755478841214990204", "0.66509604371386299437", "0.21417789517199431470",
       "0.55711783869442521588"},
  };
  for (int generator = 1; generator <= 3; ++generator) {
    CAPTURE(generator);
    b::RandomStream s(99);
    const std::vector<glm::dvec3> points = noise_points(s, 22);
    const int picked[4] = {0, 1, 20, 21};
    for (int k = 0; k < 4; ++k)
      CHECK(digits20(povc::trace::noise(points[picked[k]], generator)) == expected[generator - 1][k]);
  }
}

TEST_CASE("builtins vturbulence agrees with POV-Ray") {
  // After the 300 points above: P = <rand(S)*20-10, ... x3>, L = rand(S)*3, O = rand(S),
  // N = 1 + rand(S)*12, then #write (F, vstr(3, vturbulence(L, O, N, P), " ", 0, 20), "\n"). All
  // 100 lines agreed; these are the first two. POV-Ray rounds L and O to single precision: in
  // double the first line's y is 0.05535795..., off in the seventh digit.
  b::RandomStream s(99);
  noise_points(s, 300);
  const auto next_line = [&] {
    glm::dvec3 p;
    p.x = s.next() * 20 - 10, p.y = s.next() * 20 - 10, p.z = s.next() * 20 - 10;
    const double lambda = s.next() * 3, omega = s.next(), octaves = 1 + s.next() * 12;
    const glm::dvec3 v = b::vturbulence(lambda, omega, octaves, p);
    return b::vstr(3, {v.x, v.y, v.z, 0, 0}, 3, " ", 0, 20).value;
  };
  CHECK(next_line() == "-0.34592333213277132176 0.05535819870434700862 0.19290491962013264771");
  CHECK(next_line() == "0.12016905818160886210 -0.12086953298405883617 0.18475389259133684350");
  // vturbulence(2, 0.5, 6, <0,0,0>) and vturbulence(2, 0.5, 6, <-1e-11,-0.5,1e6>).
  const auto line = [](const glm::dvec3& v) {
    return b::vstr(3, {v.x, v.y, v.z, 0, 0}, 3, " ", 0, 20).value;
  };
  CHECK(line(b::vturbulence(2, 0.5, 6, {0, 0, 0})) ==
        "-0.87298214062500001376 0.71072957812499992780 -0.90506587500000001967");
  CHECK(line(b::vturbulence(2, 0.5, 6, {-1e-11, -0.5, 1e6})) ==
        "-0.13687642812147435278 -0.10100243436550673803 0.23875284063938678747");
  // Octaves are clamped to 1..10 (hand computation: 0 and -5 octaves act as 1, 50 as 10).
  const glm::dvec3 p(0.3, 0.7, 0.2);
  CHECK(b::vturbulence(2, 0.5, 0, p) == b::vturbulence(2, 0.5, 1, p));
  CHECK(b::vturbulence(2, 0.5, -5, p) == b::vturbulence(2, 0.5, 1, p));
  CHECK(b::vturbulence(2, 0.5, 50, p) == b::vturbulence(2, 0.5, 10, p));
}
