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
#include "liggghts_image.h"
#include "restart_image.h"
#include "util/error.h"

namespace {

using namespace servodem;
using testing::chunk_file;
using testing::liggghts_atoms;
using testing::liggghts_file;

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
  REQUIRE(r.atoms.size() == liggghts_atoms.size());
  for (std::size_t k = 0; k < liggghts_atoms.size(); ++k) {
    const io::LiggghtsAtom& a = r.atoms[k];
    const testing::Atom& e = liggghts_atoms[k];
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

TEST_CASE(
    "a LIGGGHTS 3.8 restart file is read field by field, in one or two chunks, granular or "
    "sphere") {
  const auto one = liggghts_file(1);
  CHECK(io::looks_like_liggghts_restart(one.data(), one.size()));
  check_contents(io::parse_liggghts_restart(one, "in.rst"));
  check_contents(io::parse_liggghts_restart(liggghts_file(2), "in.rst"));
  // Atom style sphere writes the same records.
  check_contents(io::parse_liggghts_restart(
      liggghts_file(1, false, "Version LIGGGHTS-PUBLIC 3.8.0", "sphere"), "in.rst"));
  CHECK(error_of(liggghts_file(1, false, "Version LIGGGHTS-PUBLIC 3.8.0", "bond"))
            .find("atom style bond (servodem reads atom styles granular and sphere)") !=
        std::string::npos);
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
