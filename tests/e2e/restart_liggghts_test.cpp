// read_restart of a LIGGGHTS 3.8 restart file (built in LIGGGHTS' layout by
// liggghts_image.h): the atoms, their groups and energies arrive, one warning says what stays
// behind, the '%' form reads its base and per-processor files, and a damaged file stops the
// script with exit code 5 and a message naming the file and the script line.
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "../unit/io/liggghts_image.h"
#include "e2e_support.h"

namespace {

using servodem::testing::chunk_file;
using servodem::testing::liggghts_atoms;
using servodem::testing::liggghts_file;

void write_bytes(const e2e::TempDir& dir, const std::string& name,
                 const std::vector<std::uint8_t>& bytes) {
  std::ofstream(dir.path() / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

std::string script(const std::string& file) {
  return "read_restart " + file + R"(
fix m1 all property/global youngsModulus peratomtype 5e6 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.8 0.8 0.8 0.8
fix m4 all property/global coefficientFriction peratomtypepair 2 0.4 0.4 0.4 0.4
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-6
fix integr all nve/sphere
compute hot hot ke
thermo_style custom step time atoms ke c_hot
thermo_modify format float %.15g
run 0
)";
}

/// Kinetic energy [J] of the helper's atoms whose group mask has `bit`.
double ke_of(std::uint32_t bit) {
  double ke = 0;
  for (const auto& a : liggghts_atoms)
    if (a.mask & bit) ke += 0.5 * a.m * (a.vx * a.vx + a.vy * a.vy + a.vz * a.vz);
  return ke;
}

void check_run(const e2e::RunResult& r) {
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  REQUIRE(blocks[0].rows.size() == 1);
  const auto& row = blocks[0].rows[0];
  CHECK(row[static_cast<std::size_t>(blocks[0].column("Step"))] == 10000);
  CHECK(row[static_cast<std::size_t>(blocks[0].column("Atoms"))] == 3);
  // As in LIGGGHTS, the time starts at 0 at the file's step.
  CHECK(row[static_cast<std::size_t>(blocks[0].column("Time"))] == 0);
  CHECK(row[static_cast<std::size_t>(blocks[0].column("KinEng"))] ==
        doctest::Approx(ke_of(1)).epsilon(1e-13));
  CHECK(row[static_cast<std::size_t>(blocks[0].column("c_hot"))] ==
        doctest::Approx(ke_of(4)).epsilon(1e-13));
  // One warning, naming the states left behind.
  const std::string all = r.out + r.err;
  const auto first = all.find(
      "is LIGGGHTS': its contact history and fix states "
      "(contacthistory (contacthistory)) are not carried over");
  CHECK(first != std::string::npos);
  CHECK(all.find("is LIGGGHTS'", first + 1) == std::string::npos);
}

}  // namespace

TEST_CASE("read_restart of a LIGGGHTS 3.8 file written by two processors") {
  e2e::TempDir dir;
  write_bytes(dir, "lg.rst", liggghts_file(2));
  dir.write("in.read", script("lg.rst"));
  check_run(e2e::run(dir, {"-in", "in.read"}));
}

TEST_CASE("read_restart of LIGGGHTS' percent form: a base file and one file per processor") {
  e2e::TempDir dir;
  write_bytes(dir, "lgbase", liggghts_file(2, true));
  write_bytes(dir, "lg0", chunk_file(0, 1));
  write_bytes(dir, "lg1", chunk_file(1, liggghts_atoms.size()));
  dir.write("in.read", script("lg%"));
  check_run(e2e::run(dir, {"-in", "in.read"}));
}

TEST_CASE("a damaged LIGGGHTS restart file stops the script at read_restart with exit code 5") {
  e2e::TempDir dir;
  auto bytes = liggghts_file(1);
  bytes.resize(bytes.size() - 3);
  write_bytes(dir, "cut.rst", bytes);
  dir.write("in.read", script("cut.rst"));
  const auto r = e2e::run(dir, {"-in", "in.read"});
  CHECK(r.exit_code == 5);
  CHECK(r.err.find("in.read:1:14") != std::string::npos);
  CHECK(r.err.find("LIGGGHTS restart file 'cut.rst'") != std::string::npos);
  CHECK(r.err.find("truncated") != std::string::npos);
  // A missing per-processor file of the '%' form is named.
  write_bytes(dir, "pbase", liggghts_file(2, true));
  write_bytes(dir, "p0", chunk_file(0, 1));
  dir.write("in.p", script("p%"));
  const auto p = e2e::run(dir, {"-in", "in.p"});
  CHECK(p.exit_code == 5);
  CHECK(p.err.find("cannot open restart file 'p1'") != std::string::npos);
}

TEST_CASE("restart-info and restart2data take LIGGGHTS 3.8 restart files") {
  e2e::TempDir dir;
  write_bytes(dir, "lg.rst", liggghts_file(2));
  const auto info = e2e::run(dir, {"restart-info", "lg.rst"});
  REQUIRE_MESSAGE(info.exit_code == 0, info.err);
  CHECK(info.out.find("LIGGGHTS restart file lg.rst\n") == 0);
  CHECK(info.out.find("step           10000 (no time step size stored)\n") != std::string::npos);
  CHECK(info.out.find("boundary pp ff fm\n") != std::string::npos);
  CHECK(info.out.find("groups         all (free) hot\n") != std::string::npos);
  CHECK(info.out.find("fix states     contacthistory (contacthistory) (not read by servodem)\n") !=
        std::string::npos);
  const auto data = e2e::run(dir, {"restart2data", "lg.rst", "lg.data"});
  REQUIRE_MESSAGE(data.exit_code == 0, data.err);
  const std::string text = dir.read("lg.data");
  CHECK(text.find("3 atoms\n2 atom types\n") != std::string::npos);
  // The atom of id 12 (type 2, diameter 6 mm, image -1 in y) as write_data writes it.
  CHECK(text.find("\n12 2 6.0000000000000001e-03 1.5000000000000000e+03 ") != std::string::npos);
  CHECK(text.find(" 0 -1 0\n") != std::string::npos);
}
