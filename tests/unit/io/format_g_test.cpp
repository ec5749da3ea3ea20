// put_g's fast path against printf's %g where it is most likely to slip: values near rounding
// ties of the sixth digit, near powers of ten, and random bit patterns over the whole range.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "io/dump_custom.h"

using namespace servodem;

namespace {
std::string printf_g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
std::string put_g_text(double v) {
  char buf[64];
  *io::put_g(buf, v) = 0;
  return buf;
}
}  // namespace

TEST_CASE("put_g matches %g at ties, powers of ten and random bit patterns") {
  std::mt19937_64 rng(2026);
  // Seven-digit numbers ending in 5 (ties of the sixth digit) and their neighbours.
  for (int k = 0; k < 200000; ++k) {
    const double m = 1000000.0 + static_cast<double>(rng() % 9000000);
    const int e = static_cast<int>(rng() % 40) - 20;
    const double v = (m + 0.5) * std::pow(10.0, e - 6);
    for (double w : {v, std::nextafter(v, 0.0), std::nextafter(v, 1e300), -v}) {
      REQUIRE(put_g_text(w) == printf_g(w));
    }
  }
  for (int e = -20; e <= 20; ++e) {
    const double p = std::pow(10.0, e);
    for (double w : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 9.999995 * p,
                     9.9999949999 * p, 0.5 * p, -p}) {
      REQUIRE(put_g_text(w) == printf_g(w));
    }
  }
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  for (int k = 0; k < 300000; ++k) {  // the fast path's whole range, 1e-16 .. 1e16
    const double v = mantissa(rng) * std::pow(10.0, static_cast<int>(rng() % 33) - 16);
    REQUIRE(put_g_text(v) == printf_g(v));
    REQUIRE(put_g_text(-v) == printf_g(-v));
  }
  for (int k = 0; k < 300000; ++k) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    REQUIRE(put_g_text(v) == printf_g(v));
  }
}
