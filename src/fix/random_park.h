#pragma once
// The deterministic random generator of the insertion fixes: the Park–Miller "minimal
// standard" generator (multiplier 16807, modulus 2^31 − 1) that LIGGGHTS seeds from each
// fix's seed word, with LIGGGHTS' rule that a seed must be a prime above 10000.

#include <cstdint>
#include <string>
#include <vector>

#include "core/state_io.h"
#include "util/vec3.h"

namespace servodem::fix {

/// Whether `n` is prime (trial division; seeds are at most 2^31 − 1).
bool is_prime(long long n);

/// The first `count` primes above max(n, 10000), for the error that rejects a seed.
std::vector<long long> primes_above(long long n, int count);

/// Empty if `seed` is a valid LIGGGHTS seed (a prime > 10000), otherwise LIGGGHTS' message.
std::string seed_error(long long seed);

/// Park–Miller minimal standard generator. The whole state is one 31-bit integer, so it is
/// written to restarts as is and a continued run draws the same numbers.
class RandomPark {
 public:
  explicit RandomPark(std::int64_t seed = 15485863) : state_(seed) {}

  /// Uniform in (0, 1) [-].
  double uniform() {
    constexpr std::int64_t a = 16807, m = 2147483647, q = 127773, r = 2836;
    const std::int64_t k = state_ / q;
    state_ = a * (state_ - k * q) - r * k;
    if (state_ < 0) state_ += m;
    return static_cast<double>(state_) * (1.0 / static_cast<double>(m));
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// A point uniform in the box [lo, hi) [m].
  Vec3 point_in(const Vec3& lo, const Vec3& hi) {
    const double x = uniform(lo.x, hi.x);
    const double y = uniform(lo.y, hi.y);
    const double z = uniform(lo.z, hi.z);
    return {x, y, z};
  }

  std::int64_t state() const { return state_; }
  void set_state(std::int64_t s) { state_ = s; }
  void write(core::StateWriter& out) const { out.put_i64(state_); }
  void read(core::StateReader& in) { state_ = in.get_i64(); }

 private:
  std::int64_t state_;
};

}  // namespace servodem::fix
