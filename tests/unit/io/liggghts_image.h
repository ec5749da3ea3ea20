#pragma once
// The LIGGGHTS restart tests' shared helper: a restart file in LIGGGHTS-PUBLIC 3.8's layout,
// made field by field as Debian's liggghts writes it (the header flags, groups with a freed
// bit, pair gran, the contacthistory fix, atom chunks of atom style granular), so tests can read
// it, cut it and flip its bytes without LIGGGHTS installed.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace servodem::testing {

/// Appends values in the native layout LIGGGHTS writes.
struct Bytes {
  std::vector<std::uint8_t> b;
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    b.insert(b.end(), c, c + n);
  }
  void i32(std::int32_t v) { raw(&v, 4); }
  void i64(std::int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) {
    i32(static_cast<std::int32_t>(s.size() + 1));
    raw(s.c_str(), s.size() + 1);
  }
  void flag_i(int f, std::int32_t v) { i32(f), i32(v); }
  void flag_b(int f, std::int64_t v) { i32(f), i64(v); }
  void flag_d(int f, double v) { i32(f), f64(v); }
  void flag_s(int f, const std::string& s) { i32(f), str(s); }
};

struct Atom {
  std::int64_t id;
  int type;
  std::uint32_t mask;
  int ix, iy, iz;
  double x, y, z, vx, vy, vz, r, m, rho, wx, wy, wz;
};

inline const std::vector<Atom> liggghts_atoms = {
    {8, 1, 1, 1, 0, 0, -0.0175, -0.0047, 0.0618, 0.449, -0.047, -1.07, 0.002, 8.3775e-05, 2500,
     -1.455, -1.43, -2.0},
    {12, 2, 5, 0, -1, 0, 0.0251, 0.0288, 0.0610, 0.373, 0.021, -1.08, 0.003, 1.6964e-04, 1500, 8.43,
     -4.52, -2.85},
    {3, 1, 5, 0, 0, 2, 0.001, 0.002, 0.003, 0, 0, 0, 0.002, 8.3775e-05, 2500, 0, 0, 1e-3},
};

inline void put_atom(Bytes& o, const Atom& a) {
  const auto bits = [](std::int64_t i) {
    double d;
    std::memcpy(&d, &i, 8);
    return d;
  };
  const std::int64_t image = (std::int64_t(a.iz + 512) << 20) | (std::int64_t(a.iy + 512) << 10) |
                             std::int64_t(a.ix + 512);
  // granular's 17 values, then the contacthistory block [size 2, 0 partners].
  const double rec[19] = {19,          a.x,  a.y,  a.z,  bits(a.id), bits(a.type), bits(a.mask),
                          bits(image), a.vx, a.vy, a.vz, a.r,        a.m,          a.rho,
                          a.wx,        a.wy, a.wz, 2,    0};
  o.raw(rec, sizeof rec);
}

/// The header (step 10000, si, box (-0.05 -0.04 0) to (0.05 0.04 0.2), boundary p p f f f m,
/// 2 types), groups all and hot, pair gran and the contacthistory fix; then `nprocs`
/// processors' chunks of liggghts_atoms, unless `base` (the base file of the '%' form).
inline std::vector<std::uint8_t> liggghts_file(
    int nprocs, bool base = false,
    const std::string& version = "Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26",
    const std::string& atom_style = "granular") {
  Bytes o;
  o.flag_s(0, version);
  o.flag_i(1, 4), o.flag_i(2, 4), o.flag_i(3, 8);
  o.flag_s(4, "si");
  o.flag_b(5, 10000);
  o.flag_i(6, 3), o.flag_i(7, nprocs), o.flag_i(8, 1), o.flag_i(9, 1), o.flag_i(10, nprocs);
  o.flag_i(11, 0), o.flag_i(12, 0);
  o.flag_i(13, 1), o.flag_i(14, 0), o.flag_i(15, 0);
  const int codes[6] = {0, 0, 1, 1, 1, 3};  // p p, f f, f m
  for (int k = 0; k < 6; ++k) o.flag_i(16 + k, codes[k]);
  o.flag_s(22, atom_style);
  o.flag_b(23, static_cast<std::int64_t>(liggghts_atoms.size()));
  o.flag_i(24, 2);
  for (int k = 0; k < 12; ++k) k % 3 == 0 ? o.flag_b(25 + k, 0) : o.flag_i(25 + k, 0);
  const double box[6] = {-0.05, 0.05, -0.04, 0.04, 0, 0.2};
  for (int k = 0; k < 6; ++k) o.flag_d(37 + k, box[k]);
  for (int k = 0; k < 6; ++k) o.flag_d(43 + k, 0.0);
  o.i32(-1);
  // Groups: 2 named, with a freed bit between them.
  o.i32(2);
  o.str("all");
  o.i32(0);
  o.str("hot");
  o.i32(-1);  // no per-type arrays
  o.i32(0);   // pair gran: model code, setflag of (1,1), (1,2), (2,2)
  o.str("gran");
  o.i64(131);
  o.i32(1), o.i32(1), o.i32(1);
  o.i32(-1);
  o.i32(1);  // one fix global state
  o.str("contacthistory");
  o.str("contacthistory");
  o.i32(16);
  o.f64(0), o.f64(3);
  o.i32(1);  // one per-atom fix state
  o.str("contacthistory");
  o.str("contacthistory");
  o.i32(2);
  if (base) return o.b;
  for (int p = 0; p < nprocs; ++p) {
    // Processor 0 holds the first atom(s), the last processor the rest.
    const std::size_t first = p == 0 ? 0 : 1 + static_cast<std::size_t>(p - 1);
    const std::size_t last = p == nprocs - 1 ? liggghts_atoms.size() : first + 1;
    o.i32(static_cast<std::int32_t>(19 * (last - first)));
    for (std::size_t k = first; k < last; ++k) put_atom(o, liggghts_atoms[k]);
  }
  return o.b;
}

/// The per-processor file of the '%' form holding liggghts_atoms[first, last).
inline std::vector<std::uint8_t> chunk_file(std::size_t first, std::size_t last) {
  Bytes o;
  o.i32(static_cast<std::int32_t>(19 * (last - first)));
  for (std::size_t k = first; k < last; ++k) put_atom(o, liggghts_atoms[k]);
  return o.b;
}

}  // namespace servodem::testing
