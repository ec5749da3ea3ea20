#pragma once
// Binary payloads of restart sections: a writer that appends little-endian values to a
// byte buffer and a reader that takes them back, failing cleanly on a short payload.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "util/vec3.h"

namespace servodem::core {

class StateWriter {
 public:
  void put_u64(std::uint64_t v) { put_raw(&v, sizeof v); }
  void put_i64(std::int64_t v) { put_raw(&v, sizeof v); }
  void put_i32(std::int32_t v) { put_raw(&v, sizeof v); }
  void put_bool(bool v) { put_u8(v ? 1 : 0); }
  void put_u8(std::uint8_t v) { bytes_.push_back(v); }
  void put_double(double v) { put_raw(&v, sizeof v); }
  void put_vec3(const Vec3& v) {
    put_double(v.x);
    put_double(v.y);
    put_double(v.z);
  }
  void put_string(const std::string& s) {
    put_u64(s.size());
    put_raw(s.data(), s.size());
  }
  void put_doubles(const std::vector<double>& v) {
    put_u64(v.size());
    put_raw(v.data(), v.size() * sizeof(double));
  }
  void put_vec3s(const std::vector<Vec3>& v) {
    put_u64(v.size());
    for (const Vec3& x : v) put_vec3(x);
  }
  void put_raw(const void* data, std::size_t n) {
    if (n == 0) return;
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads a payload; any read past the end throws an io error naming `what`.
class StateReader {
 public:
  StateReader(const std::uint8_t* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}
  std::uint64_t get_u64() { return get<std::uint64_t>(); }
  std::int64_t get_i64() { return get<std::int64_t>(); }
  std::int32_t get_i32() { return get<std::int32_t>(); }
  std::uint8_t get_u8() { return get<std::uint8_t>(); }
  bool get_bool() { return get_u8() != 0; }
  double get_double() { return get<double>(); }
  Vec3 get_vec3() {
    Vec3 v;
    v.x = get_double();
    v.y = get_double();
    v.z = get_double();
    return v;
  }
  std::string get_string();
  std::vector<double> get_doubles();
  std::vector<Vec3> get_vec3s();
  void get_raw(void* out, std::size_t n);
  std::size_t remaining() const { return size_ - pos_; }
  const std::string& what() const { return what_; }
  /// A count read from the file that must fit in what is left (each item `item_bytes`).
  std::uint64_t get_count(std::size_t item_bytes);

 private:
  template <class T>
  T get() {
    T v;
    get_raw(&v, sizeof v);
    return v;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace servodem::core
