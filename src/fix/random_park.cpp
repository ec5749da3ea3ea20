#include "fix/random_park.h"

#include <fmt/format.h>

#include <algorithm>

namespace servodem::fix {

bool is_prime(long long n) {
  if (n < 2) return false;
  if (n % 2 == 0) return n == 2;
  for (long long d = 3; d * d <= n; d += 2)
    if (n % d == 0) return false;
  return true;
}

std::vector<long long> primes_above(long long n, int count) {
  std::vector<long long> out;
  for (long long k = std::max(n, 10000LL) + 1; static_cast<int>(out.size()) < count; ++k)
    if (is_prime(k)) out.push_back(k);
  return out;
}

std::string seed_error(long long seed) {
  if (seed > 10000 && seed < 2147483647 && is_prime(seed)) return {};
  std::string list;
  for (long long p : primes_above(seed > 0 && seed < 2147483647 ? seed : 10000, 5))
    list += fmt::format("{}{}", list.empty() ? "" : ", ", p);
  return fmt::format(
      "Random number generation: It is required that the random seed value is > 10000 and a prime "
      "number; the next primes are {}",
      list);
}

}  // namespace servodem::fix
