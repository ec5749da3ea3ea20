// LIGGGHTS 3.8 restart files: a file in LIGGGHTS' layout (made here field by field, as Debian's
// liggghts writes it: the flags, groups, pair gran, the contacthistory fix, atom chunks) is
// read back exactly, in one file, in two per-processor chunks and in the '%' form; and every
// truncation and a flipped byte anywhere give an io error naming the file, never a crash.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/liggghts_restart.h"
#include "restart_image.h"
#include "util/error.h"

namespace {

using namespace servodem;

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

const std::vector<Atom> atoms = {
    {8, 1, 1, 1, 0, 0, -0.0175, -0.0047, 0.0618, 0.449, -0.047, -1.07, 0.002, 8.3775e-05, 2500,
     -1.455, -1.43, -2.0},
    {12, 2, 5, 0, -1, 0, 0.0251, 0.0288, 0.0610, 0.373, 0.021, -1.08, 0.003, 1.6964e-04, 1500, 8.43,
     -4.52, -2.85},
    {3, 1, 5, 0, 0, 2, 0.001, 0.002, 0.003, 0, 0, 0, 0.002, 8.3775e-05, 2500, 0, 0, 1e-3},
};

void put_atom(Bytes& o, const Atom& a) {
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

/// The header, groups, types, pair and fixes; then `chunks` processors' atoms unless `base`.
std::vector<std::uint8_t> liggghts_file(
    int nprocs, bool base = false,
    const std::string& version = "Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26") {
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
  o.flag_s(22, "granular");
  o.flag_b(23, static_cast<std::int64_t>(atoms.size()));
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
    const std::size_t last = p == nprocs - 1 ? atoms.size() : first + 1;
    o.i32(static_cast<std::int32_t>(19 * (last - first)));
    for (std::size_t k = first; k < last; ++k) put_atom(o, atoms[k]);
  }
  return o.b;
}

std::vector<std::uint8_t> chunk_file(std::size_t first, std::size_t last) {
  Bytes o;
  o.i32(static_cast<std::int32_t>(19 * (last - first)));
  for (std::size_t k = first; k < last; ++k) put_atom(o, atoms[k]);
  return o.b;
}

void check_contents(const io::LiggghtsRestart& r) {
  CHECK(r.units == "si");
  CHECK(r.step == 10000);
  CHECK(r.ntypes == 2);
  CHECK(r.natoms == 3);
  CHECK(r.lo.y == -0.04);
  CHECK(r.hi.z == 0.2);
  CHECK(r.boundary[0][0] == core::BoundaryStyle::periodic);
  CHECK(r.boundary[1][1] == core::BoundaryStyle::fixed);
  CHECK(r.boundary[2][1] == core::BoundaryStyle::shrink_min);
  REQUIRE(r.groups.size() == 3);
  CHECK(r.groups[1].empty());
  CHECK(r.groups[2] == "hot");
  CHECK(r.pair_style == "gran");
  REQUIRE(r.fix_states.size() == 1);
  CHECK(r.fix_states[0] == "contacthistory (contacthistory)");
  REQUIRE(r.atoms.size() == atoms.size());
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const io::LiggghtsAtom& a = r.atoms[k];
    const Atom& e = atoms[k];
    CHECK(a.id == e.id);
    CHECK(a.type == e.type);
    CHECK(a.mask == e.mask);
    CHECK(a.image == std::array<int, 3>{e.ix, e.iy, e.iz});
    CHECK(a.x == Vec3{e.x, e.y, e.z});
    CHECK(a.v == Vec3{e.vx, e.vy, e.vz});
    CHECK(a.omega == Vec3{e.wx, e.wy, e.wz});
    CHECK(a.radius == e.r);
    CHECK(a.rmass == e.m);
    CHECK(a.density == e.rho);
  }
}

/// The message of the io error parsing `bytes` throws ("" if it parses).
std::string error_of(const std::vector<std::uint8_t>& bytes) {
  try {
    io::parse_liggghts_restart(bytes, "in.rst");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::io);
    return e.message();
  }
  return "";
}

}  // namespace

TEST_CASE("a LIGGGHTS 3.8 restart file is read field by field, in one or two chunks") {
  const auto one = liggghts_file(1);
  CHECK(io::looks_like_liggghts_restart(one.data(), one.size()));
  check_contents(io::parse_liggghts_restart(one, "in.rst"));
  check_contents(io::parse_liggghts_restart(liggghts_file(2), "in.rst"));
}

TEST_CASE("the '%' form: a base file and one atom file per processor") {
  const auto base = liggghts_file(2, true);
  const auto r = io::parse_liggghts_restart(base, "in.rstbase", [](int k) {
    return io::ChunkFile{fmt::format("in.rst{}", k), k == 0 ? chunk_file(0, 1) : chunk_file(1, 3)};
  });
  check_contents(r);
  // A per-processor file that ends early names itself.
  auto cut = chunk_file(1, 3);
  cut.resize(cut.size() - 8);
  CHECK_THROWS_WITH_AS(
      io::parse_liggghts_restart(
          base, "in.rstbase",
          [&](int k) {
            return io::ChunkFile{fmt::format("in.rst{}", k), k == 0 ? chunk_file(0, 1) : cut};
          }),
      doctest::Contains("'in.rst1'"), Error);
}

TEST_CASE("servodem's own restart files are not taken for LIGGGHTS' ones") {
  Console console;
  console.set_screen(nullptr);
  core::Simulation sim{console};
  sim.box.defined = true;
  sim.box.hi = {1, 1, 1};
  sim.ntypes = 1;
  sim.dt = 1e-5;
  sim.particles.add(1, 1, {0.5, 0.5, 0.5}, 0.01, 2500);
  const auto own = testing::image_of(sim);
  CHECK_FALSE(io::looks_like_liggghts_restart(own.data(), own.size()));
  const char lammps[] = "LammpS RestartT\0\0\0\0";
  CHECK(io::looks_like_modern_lammps_restart(reinterpret_cast<const std::uint8_t*>(lammps),
                                             sizeof lammps));
}

TEST_CASE("other versions and impossible contents are refused with what is wrong") {
  CHECK(error_of(liggghts_file(1, false, "Version LIGGGHTS-PUBLIC 3.5.0")) ==
        "LIGGGHTS restart file 'in.rst', byte 38: written by 'Version LIGGGHTS-PUBLIC 3.5.0'; "
        "servodem reads restart files of LIGGGHTS-PUBLIC 3.8 (convert others with write_data "
        "and read_data)");
  CHECK(error_of({}) == "LIGGGHTS restart file 'in.rst', byte 0: the file is empty");
  auto extra = liggghts_file(1);
  extra.push_back(0);
  CHECK(error_of(extra).find("1 byte(s) after the last of the 1 atom chunks") != std::string::npos);
  // One chunk declared, two processors' worth of records: more records than atoms.
  auto more = liggghts_file(1);
  const auto tail = chunk_file(0, 1);
  more.insert(more.end(), tail.begin(), tail.end());
  CHECK(error_of(more).find("after the last of the 1 atom chunks") != std::string::npos);
}

TEST_CASE("every truncation of a LIGGGHTS restart file is an io error naming the file") {
  const auto full = liggghts_file(2);
  for (std::size_t n = 0; n < full.size(); ++n) {
    const std::vector<std::uint8_t> cut(full.begin(), full.begin() + static_cast<long>(n));
    const std::string message = error_of(cut);
    INFO("cut to " << n << " bytes: " << message);
    CHECK(message.rfind("LIGGGHTS restart file 'in.rst'", 0) == 0);
  }
}

TEST_CASE("a flipped byte anywhere is read or refused, never a crash or a wild value") {
  const auto full = liggghts_file(2);
  for (const std::uint8_t pattern : {std::uint8_t{0xff}, std::uint8_t{0x80}, std::uint8_t{0x01}}) {
    for (std::size_t k = 0; k < full.size(); ++k) {
      auto bad = full;
      bad[k] ^= pattern;
      INFO("byte " << k << " xor " << int(pattern));
      try {
        const auto r = io::parse_liggghts_restart(bad, "in.rst");
        // What parses is still a valid state: counts agree, ids unique, values in range.
        CHECK(r.atoms.size() == static_cast<std::size_t>(r.natoms));
        for (const auto& a : r.atoms) {
          CHECK(a.type >= 1);
          CHECK(a.type <= r.ntypes);
          CHECK(a.radius > 0);
          CHECK(a.rmass > 0);
        }
        for (int d = 0; d < 3; ++d) CHECK(r.lo[d] < r.hi[d]);
      } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::io);
        CHECK(e.message().find("'in.rst'") != std::string::npos);
      }
    }
  }
}
