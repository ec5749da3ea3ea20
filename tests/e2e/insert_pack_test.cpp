// insert/pack places as many particles as LIGGGHTS 3.8 for the same region, volume fraction and
// default maxattempt, and prints LIGGGHTS' per-insertion report. The reference counts are
// LIGGGHTS 3.8 runs of these scripts (serial): a two-size mix (r 3 / 5 mm, 30/70 by mass).
#include <doctest/doctest.h>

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
  // in one insertion with maxattempt 50 (one budget of 50 per particle wanted). 3 %.
  const long b = run_pack(block, "yes", 0.45), c = run_pack(cylinder, "yes", 0.45);
  CHECK(b >= 340);
  CHECK(b <= 361);
  CHECK(c >= 267);
  CHECK(c <= 283);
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
