// Insertion scripts LIGGGHTS 3.8 rejects are rejected here too, with located errors: the seed
// not first, a shared keyword after the style's own, a seed shared with the distribution or
// its templates, and counts beyond LIGGGHTS' int.
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

const std::string head =
    std::string(scenes::insertion_box) + R"(region ins block -0.04 0.04 -0.04 0.04 0.0 0.1 units box
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.003
fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.005
fix pdd1 all particledistribution/discrete 32452843 2 pts1 0.3 pts2 0.7
)";

// "in.bad:22:COL: error: " where COL is where `word` starts in `line` (line 22).
std::string at(const std::string& line, const std::string& word) {
  return "in.bad:22:" + std::to_string(line.find(word) + 1) + ": error: ";
}

// Runs `head` + the insertion line (line 22) + a short run; returns the result.
e2e::RunResult run_line(const std::string& line) {
  e2e::TempDir dir;
  dir.write("in.bad", head + line + "\nfix integr all nve/sphere\nrun 1\n");
  return e2e::run(dir, {"-in", "in.bad", "-log", "none"});
}

}  // namespace

TEST_CASE("insert/pack: distributiontemplate after region is rejected, as LIGGGHTS does") {
  const std::string line =
      "fix ins all insert/pack seed 32452867 insert_every once region ins "
      "volumefraction_region 0.3 distributiontemplate pdd1";
  const auto r = run_line(line);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(at(line, "distributiontemplate") +
                   "insert/pack: 'distributiontemplate' must come before 'region'") !=
        std::string::npos);
  const auto v = run_line(
      "fix ins all insert/pack seed 32452867 distributiontemplate pdd1 region ins "
      "volumefraction_region 0.3 all_in yes");
  CHECK(v.exit_code == 2);
  CHECK(v.err.find("insert/pack: 'all_in' must come before 'region'") != std::string::npos);
}

TEST_CASE("insertion: the seed comes first, as LIGGGHTS reads it") {
  const std::string line =
      "fix ins all insert/pack distributiontemplate pdd1 seed 32452867 region ins "
      "volumefraction_region 0.3";
  const auto r = run_line(line);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(at(line, "distributiontemplate") +
                   "insert/pack: expecting keyword 'seed' first") != std::string::npos);
}

TEST_CASE("insertion: a seed equal to the distribution's or a template's is rejected") {
  for (const char* seed : {"15485863", "32452843"}) {
    const std::string line = std::string("fix ins all insert/pack seed ") + seed +
                             " distributiontemplate pdd1 region ins volumefraction_region 0.3";
    const auto r = run_line(line);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(at(line, seed) +
                     "Random number generation: It is required that all "
                     "the random seeds of this fix insert/pack, the random seed of particle "
                     "distribution fix (id pdd1)") != std::string::npos);
  }
}

TEST_CASE("insertion: counts beyond LIGGGHTS' int are located input errors, not exit 70") {
  const std::string line =
      "fix ins all insert/pack seed 32452867 distributiontemplate pdd1 region ins "
      "particles_in_region 100000000000";
  const auto r = run_line(line);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(at(line, "100000000000") + "particles_in_region must be at most 2147483647") !=
        std::string::npos);
  // A mass target worth more particles than that is found at the insertion, still located.
  const auto m = run_line(
      "fix ins all insert/pack seed 32452867 distributiontemplate pdd1 overlapcheck no "
      "region ins mass_in_region 1e12");
  CHECK(m.exit_code == 3);
  CHECK(m.err.find("in.bad:22:1: error: fix ins insert/pack: ") != std::string::npos);
  CHECK(m.err.find("more than the 2147483647 one insertion may place") != std::string::npos);
}

TEST_CASE("insertion: a region reaching outside a box with a fixed side is refused, as LIGGGHTS") {
  // Before, servodem inserted there and the particles outside were lost at once.
  const std::string region_out = "region up block -0.04 0.04 -0.04 0.04 0.1 0.3 units box\n";
  const std::string pack =
      "fix ins all insert/pack seed 32452867 distributiontemplate pdd1 insert_every once "
      "overlapcheck yes all_in yes region up particles_in_region 20";
  e2e::TempDir dir;
  std::string fixed = head + region_out + pack + "\nfix integr all nve/sphere\nrun 1\n";
  fixed.replace(fixed.find("boundary m m m"), 14, "boundary f f f");
  dir.write("in.fixed", fixed);
  const auto r = e2e::run(dir, {"-in", "in.fixed", "-log", "none"});
  CHECK(r.exit_code == 3);
  CHECK_MESSAGE(r.err.find("in.fixed:23:1: error: fix ins insert/pack: insertion region 'up' "
                           "extends outside the simulation box in z (0.1 to 0.3 m, the box -0.01 "
                           "to 0.15 m) and the box has a fixed boundary") != std::string::npos,
                r.err);
  // Shrink-wrapped sides (m m m) may reach beyond: LIGGGHTS inserts there too.
  dir.write("in.m", head + region_out + pack + "\nfix integr all nve/sphere\nrun 1\n");
  CHECK(e2e::run(dir, {"-in", "in.m", "-log", "none"}).exit_code == 0);
}
