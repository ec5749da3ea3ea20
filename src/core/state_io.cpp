#include "core/state_io.h"

#include <fmt/format.h>

#include "util/error.h"

namespace servodem::core {

void StateReader::get_raw(void* out, std::size_t n) {
  if (n > size_ - pos_)
    io_error(fmt::format("{}: the section ends early (needed {} more byte(s) at offset {} of {})",
                         what_, n, pos_, size_));
  if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not see
  std::memcpy(out, data_ + pos_, n);
  pos_ += n;
}

std::uint64_t StateReader::get_count(std::size_t item_bytes) {
  const std::uint64_t n = get_u64();
  if (item_bytes > 0 && n > (size_ - pos_) / item_bytes)
    io_error(fmt::format("{}: a count of {} does not fit in the {} byte(s) left", what_, n,
                         size_ - pos_));
  return n;
}

std::string StateReader::get_string() {
  const std::uint64_t n = get_count(1);
  std::string s(n, '\0');
  get_raw(s.data(), n);
  return s;
}

std::vector<double> StateReader::get_doubles() {
  const std::uint64_t n = get_count(sizeof(double));
  std::vector<double> v(n);
  get_raw(v.data(), n * sizeof(double));
  return v;
}

std::vector<Vec3> StateReader::get_vec3s() {
  const std::uint64_t n = get_count(3 * sizeof(double));
  std::vector<Vec3> v(n);
  for (auto& x : v) x = get_vec3();
  return v;
}

}  // namespace servodem::core
