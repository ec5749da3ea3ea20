// insert/pack places as many particles as LIGGGHTS 3.8 for the same region, volume fraction and
// default maxattempt, and prints LIGGGHTS' per-insertion report. The reference counts are
// LIGGGHTS 3.8 runs of these scripts (serial): a two-size mix (r 3 / 5 mm, 30/70 by mass).
#include <doctest/doctest.h>

#include <iterator>
#include <regex>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// A 0.1 × 0.1 × 0.16 m box; `region` is the insertion region; the target volume fraction φ.
std::string pack_script(const std::string& region, const std::string& all_in, double phi) {
  return scenes::insertion_box + region +
         R"(
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.003
fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.005
fix pdd1 all particledistribution/discrete 32452843 2 pts1 0.3 pts2 0.7
fix ins all insert/pack seed 32452867 distributiontemplate pdd1 insert_every once overlapcheck yes all_in )" +
         all_in + " region ins volumefraction_region " + std::to_string(phi) + R"(
fix integr all nve/sphere
thermo_style custom step atoms ke
run 1
)";
}

const std::string block = "region ins block -0.04 0.04 -0.04 0.04 0.0 0.1 units box";
const std::string cylinder = "region ins cylinder z 0 0 0.04 0.0 0.1 units box";

// The count of the report line "INFO: Particle insertion ins: inserted N particle templates".
long inserted(const std::string& out) {
  std::smatch m;
  REQUIRE(
      std::regex_search(out, m, std::regex(R"(INFO: Particle insertion ins: inserted (\d+) )")));
  return std::stol(m[1]);
}

long run_pack(const std::string& region, const std::string& all_in, double phi) {
  e2e::TempDir dir;
  dir.write("in.pack", pack_script(region, all_in, phi));
  const auto r = e2e::run(dir, {"-in", "in.pack", "-log", "none"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  return inserted(r.out);
}

}  // namespace

TEST_CASE("insert/pack fills a volume fraction 0.3 of a block or a cylinder, all_in yes and no") {
  // LIGGGHTS 3.8 places the whole target: 766 in the block, 602 in the cylinder.
  for (const char* all_in : {"yes", "no"}) {
    CHECK(run_pack(block, all_in, 0.3) == 766);
    CHECK(run_pack(cylinder, all_in, 0.3) == 602);
  }
}

TEST_CASE("insert/pack places as many as LIGGGHTS 3.8 where the target does not fit") {
  // φ 0.45 with all_in yes: LIGGGHTS 3.8 places 350 (block) and 275 (cylinder) of 1149 / 901
  // in one insertion with maxattempt 50 (one budget of 50 per particle wanted); the same
  // positions drawn, the same counts.
  CHECK(run_pack(block, "yes", 0.45) == 350);
  CHECK(run_pack(cylinder, "yes", 0.45) == 275);
}

TEST_CASE("insert/pack prints LIGGGHTS' reports, and verbose no silences the per-insertion one") {
  e2e::TempDir dir;
  dir.write("in.pack", pack_script(block, "no", 0.3));
  const auto r = e2e::run(dir, {"-in", "in.pack"});
  REQUIRE(r.exit_code == 0);
  const std::string report = "INFO: Particle insertion ins: inserted 766 particle templates (mass ";
  const auto at = r.out.find(report);
  REQUIRE(at != std::string::npos);
  CHECK(std::regex_search(
      r.out.substr(at),
      std::regex(
          R"(^INFO: Particle insertion ins: inserted 766 particle templates \(mass \d\.\d{6}e-01\) at step 1
 - a total of 766 particle templates \(mass \d\.\d{6}e-01\) inserted so far\.
)")));
  CHECK(r.log.find(report) != std::string::npos);
  // At the run's set-up, as LIGGGHTS' print_stats_start.
  CHECK(r.out.find("INFO: Particle insertion ins: inserting every 0 steps\n") < at);

  std::string quiet = pack_script(block, "no", 0.3);
  quiet.replace(quiet.find("overlapcheck yes"), 16, "overlapcheck yes verbose no");
  dir.write("in.quiet", quiet);
  const auto q = e2e::run(dir, {"-in", "in.quiet"});
  REQUIRE(q.exit_code == 0);
  CHECK(q.out.find("INFO: Particle insertion ins: inserted") == std::string::npos);
  // LIGGGHTS prints its run-start line whatever verbose says.
  CHECK(q.out.find("INFO: Particle insertion ins: inserting every 0 steps") != std::string::npos);
}

namespace {

// A 8 × 8 × 4 lattice of 256 spheres (r 4 mm) on the floor of the insertion box, its lowest
// layer poking out below the region; then insert/pack tops up the region to `target`.
std::string topup_script(const std::string& all_in, const std::string& overlapcheck, int target,
                         double region_top) {
  return scenes::insertion_box + std::string(R"(
variable ix loop 8
label lx
variable iy loop 8
label ly
variable iz loop 4
label lz
variable px equal -0.035+(${ix}-1)*0.01
variable py equal -0.035+(${iy}-1)*0.01
variable pz equal 0.002+(${iz}-1)*0.01
create_atoms 1 single ${px} ${py} ${pz} units box
next iz
jump SELF lz
next iy
jump SELF ly
next ix
jump SELF lx
set group all diameter 0.008 density 2500
region ins block -0.04 0.04 -0.04 0.04 0.0 )") +
         std::to_string(region_top) + R"( units box
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.004
fix pdd1 all particledistribution/discrete 32452843 1 pts1 1.0
fix ins all insert/pack seed ${seed} distributiontemplate pdd1 insert_every once overlapcheck )" +
         overlapcheck + " all_in " + all_in + " particles_in_region " + std::to_string(target) +
         R"( region ins
fix integr all nve/sphere
thermo_style custom step atoms
run 1
)";
}

long run_topup(const std::string& all_in, const std::string& overlapcheck, int target,
               double region_top, long seed) {
  e2e::TempDir dir;
  dir.write("in.topup", topup_script(all_in, overlapcheck, target, region_top));
  const auto r =
      e2e::run(dir, {"-in", "in.topup", "-log", "none", "-var", "seed", std::to_string(seed)});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  return inserted(r.out);
}

const long topup_seeds[] = {32452867, 49979687, 86028121, 67867967, 15485867};

}  // namespace

TEST_CASE("insert/pack counts what a region holds by centres, all_in or not, as LIGGGHTS 3.8") {
  // 256 centres inside, the lowest 64 spheres reaching below the region: LIGGGHTS 3.8 wants
  // 1000 - 256 = 744 either way (and 420 - 256 = 164 places all with overlapcheck).
  for (const char* all_in : {"yes", "no"}) {
    CHECK(run_topup(all_in, "no", 1000, 0.1, topup_seeds[0]) == 744);
    CHECK(run_topup(all_in, "yes", 420, 0.1, topup_seeds[0]) == 164);
  }
}

TEST_CASE("insert/pack tops up a partly filled region with LIGGGHTS 3.8's larger attempt budget") {
  // The region's lower half holds 256 of the 600 wanted: LIGGGHTS 3.8 divides the attempts
  // (maxattempt per particle due) by the 57 % still missing, and draws the same positions
  // (its region generator), so the counts are LIGGGHTS 3.8's for each seed (maxattempt alone
  // gave 503 and 766 in all).
  const long liggghts_all_in[] = {119, 112, 118, 120, 119};
  const long liggghts_centres[] = {184, 179, 180, 178, 168};
  for (std::size_t k = 0; k < std::size(topup_seeds); ++k) {
    CAPTURE(topup_seeds[k]);
    CHECK(run_topup("yes", "yes", 600, 0.05, topup_seeds[k]) == liggghts_all_in[k]);
    CHECK(run_topup("no", "yes", 600, 0.05, topup_seeds[k]) == liggghts_centres[k]);
  }
}

TEST_CASE("insert/pack every N steps continues exactly from a restart file") {
  // The region generator, its volume estimates (shrink-wrapped box: one per insertion) and the
  // distribution's split generator all travel in the file.
  e2e::TempDir dir;
  // The insertion box's script split where its physics begins: the box for the first run,
  // the physics again after read_restart.
  const std::string box_script = scenes::insertion_box;
  const std::size_t physics_at = box_script.find("neighbor");
  const std::string head = box_script.substr(0, physics_at);
  const std::string physics =
      box_script.substr(physics_at) + R"(region ins cylinder z 0 0 0.04 0.09 0.12 units box
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.003
fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.005
fix pdd1 all particledistribution/discrete 32452843 2 pts1 0.3 pts2 0.7
fix ins all insert/pack seed 32452867 distributiontemplate pdd1 insert_every 300 overlapcheck yes all_in yes vel constant 0. 0. -5. region ins volumefraction_region 0.2
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
atom_modify sort 0 0.0
thermo_style custom step atoms ke
thermo_modify format float %.17g
thermo 100
)";
  dir.write("in.full", head + physics + "run 1500\n");
  dir.write("in.first", head + physics + "run 700\nwrite_restart s.rst\n");
  dir.write("in.second", scenes::tail("s.rst", physics) + "run 800\n");
  const scenes::SplitRun split = scenes::run_split_at_restart(dir);
  int compared = 0;
  for (const auto& row : split.continued) {
    auto it = split.full.find(row.first);
    REQUIRE(it != split.full.end());
    CHECK_MESSAGE(it->second == row.second, "step ", row.first);
    ++compared;
  }
  CHECK(compared == 9);
  CHECK(split.full_log.find("inserted") != std::string::npos);
}
