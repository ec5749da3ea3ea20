// The reference scene's in.settle runs unchanged except for a shorter settling run: insert/pack
// must place all 2500 spheres (r 2.2 and 2.8 mm, 40/60 by mass) in one step, and the same
// script run twice must print the same digits (fixed box).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "e2e_support.h"
#include "scenes.h"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// in.settle with `run 25000` cut to `steps` and float output at full precision.
std::string shortened_settle(int steps) {
  std::string text = read_text(e2e::shared_root() + "/scenes/servo_plate/in.settle");
  std::string run_line = "run ";
  run_line += std::to_string(steps);
  text = std::regex_replace(text, std::regex(R"(run\s+25000)"), run_line);
  text = std::regex_replace(text, std::regex(R"(thermo_modify\s+lost ignore norm no)"),
                            "thermo_modify lost ignore norm no format float %.17g");
  return text;
}

}  // namespace

TEST_CASE("in.settle inserts 2500 particles and runs, and two runs give identical digits") {
  if (e2e::shared_root().empty()) {
    MESSAGE("no reference scene folder; skipped");
    return;
  }
  const std::string script = shortened_settle(2000);
  REQUIRE(script.find("run 2000") != std::string::npos);
  std::vector<std::string> rows[2];
  for (int k = 0; k < 2; ++k) {
    e2e::TempDir dir;
    dir.write("in.settle", script);
    const auto r = e2e::run(dir, {"-in", "in.settle"});
    INFO(r.out, r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.log.find("Less insertions than requested") == std::string::npos);
    const auto blocks = e2e::thermo_blocks(r.log);
    REQUIRE(blocks.size() == 2);
    const int atoms = blocks[1].column("Atoms");
    REQUIRE(atoms >= 0);
    for (const auto& row : blocks[1].rows) CHECK(row[static_cast<std::size_t>(atoms)] == 2500);
    // The run-1 block ends with the inserted particles too.
    CHECK(blocks[0].rows.back()[static_cast<std::size_t>(blocks[0].column("Atoms"))] == 2500);
    // The bed is inside the insertion region and falling.
    const int zmax = blocks[1].column("c_zmax");
    CHECK(blocks[1].rows.front()[static_cast<std::size_t>(zmax)] <= 0.08);
    CHECK(blocks[1].rows.back()[static_cast<std::size_t>(zmax)] <
          blocks[1].rows.front()[static_cast<std::size_t>(zmax)]);
    REQUIRE(dir.exists("bed.data"));
    CHECK(dir.read("bed.data").find("2500 atoms") != std::string::npos);
    rows[k] = e2e::thermo_row_lines(r.log);
  }
  CHECK(rows[0] == rows[1]);
}

TEST_CASE("insert/pack reports when fewer particles fit than asked") {
  e2e::TempDir dir;
  dir.write("in.full", R"(atom_style granular
boundary f f f
units si
region domain block 0 0.01 0 0.01 0 0.01 units box
create_box 1 domain
)" + scenes::contact_block() +
                           R"(timestep 1e-5
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.001
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/pack seed 32452867 distributiontemplate pdd maxattempt 20 insert_every once &
    overlapcheck yes all_in yes region domain particles_in_region 1000
fix integr all nve/sphere
thermo_style custom step atoms
run 1
)");
  const auto r = e2e::run(dir, {"-in", "in.full"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.log.find("WARNING: Particle insertion: Less insertions than requested") !=
        std::string::npos);
  CHECK(r.log.find("of 1000 particles inserted") != std::string::npos);
}

TEST_CASE("particletemplate/sphere rejects a seed that is not a prime above 10000") {
  e2e::TempDir dir;
  dir.write("in.seed", R"(atom_style granular
region domain block 0 1 0 1 0 1 units box
create_box 1 domain
fix pts all particletemplate/sphere 12345 atom_type 1 density constant 2500 radius constant 0.001
)");
  const auto r = e2e::run(dir, {"-in", "in.seed"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(
            "in.seed:4:37: error: Random number generation: It is required that the random seed "
            "value is > 10000 and a prime number") != std::string::npos);
  CHECK(r.err.find("12347") != std::string::npos);  // the next prime is offered
}
