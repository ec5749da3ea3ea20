// The raw writers the dumps format rows with: put_g prints what printf's %g prints, put_int the
// integer, put_exact the shortest text that reads back to the same double; each stays within
// the room the dumps reserve per value.

#include <doctest/doctest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "io/dump_custom.h"
#include "io/dump_custom_vtk.h"

using namespace servodem;

TEST_CASE("put_g is printf's %g, within 13 characters") {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> mant(-10.0, 10.0);
  std::uniform_int_distribution<int> expo(-320, 308);
  for (int k = 0; k < 100000; ++k) {
    const double v = mant(rng) * std::pow(10.0, expo(rng));
    if (!std::isfinite(v)) continue;
    char want[64], got[64];
    std::snprintf(want, sizeof want, "%g", v);
    char* end = io::put_g(got, v);
    REQUIRE(end - got <= 13);
    *end = 0;
    REQUIRE(std::string(got) == want);
  }
  for (double v : {-0.0, -1.7976931348623157e308, -2.2250738585072014e-308, 4.9e-324}) {
    char want[64], got[64];
    std::snprintf(want, sizeof want, "%g", v);
    *io::put_g(got, v) = 0;
    CHECK(std::string(got) == want);
  }
}

TEST_CASE("put_int prints the integer value, within 11 characters") {
  for (double v : {0.0, 1.0, -1.0, 2147483647.0, -2147483648.0, 12345.0}) {
    char got[32];
    char* end = io::put_int(got, v);
    CHECK(end - got <= 11);
    *end = 0;
    CHECK(std::string(got) == std::to_string(static_cast<int>(v)));
  }
}

TEST_CASE("put_exact reads back to the same double, within 24 characters, -0 as 0") {
  std::mt19937_64 rng(99);
  for (int k = 0; k < 100000; ++k) {
    std::uint64_t bits = rng();
    double v;
    static_assert(sizeof v == sizeof bits);
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    char got[64];
    char* end = io::put_exact(got, v);
    REQUIRE(end - got <= 24);
    double back = 0;
    std::from_chars(got, end, back);
    REQUIRE(back == v);
  }
  char z[32];
  *io::put_exact(z, -0.0) = 0;
  CHECK(std::string(z) == "0");
}
