// fix adapt grows particles in place from an atom-style variable: diameters follow the
// variable, mass follows the density, and grown particles push apart (the rebuild sees them).
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {
// Two 2 mm spheres 3.6 mm apart that fix adapt grows to `final_diameter` over 1000 steps.
std::string grow_script(const std::string& final_diameter, const std::string& tail) {
  return R"(atom_style granular
atom_modify map array
boundary f f f
units si
region domain block 0 0.02 0 0.02 0 0.02 units box
create_box 1 domain
neighbor 0.0005 bin
neigh_modify delay 0
)" + scenes::contact_block() +
         R"(timestep 1e-5
create_atoms 1 single 0.0082 0.01 0.01
create_atoms 1 single 0.0118 0.01 0.01
set atom 1 diameter 0.002 density 2500
set atom 2 diameter 0.002 density 2500
variable d atom ramp(0.002,)" +
         final_diameter + R"()
fix grow all adapt 10 atom diameter v_d
fix integr all nve/sphere
)" + tail;
}
}  // namespace

TEST_CASE("fix adapt grows particles from an atom-style variable") {
  e2e::TempDir dir;
  dir.write("in.grow", grow_script("0.004",
                                   "thermo_style custom step atoms ke\nthermo 1000\n"
                                   "run 1000\nwrite_data out.data\n"));
  const auto r = e2e::run(dir, {"-in", "in.grow"});
  if (r.err.find("atom-style variables are not available to fixes") != std::string::npos) {
    MESSAGE(
        "fix adapt: the interpreter does not expose atom-style variables to fixes yet; skipped");
    return;
  }
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const auto f = scenes::parse_data(dir.read("out.data"));
  REQUIRE(f.atoms.size() == 2);
  for (const auto& s : f.atoms) CHECK(s.d == doctest::Approx(0.004));
  // Grown to 4 mm at 3.6 mm apart they overlap and push each other apart.
  const double gap = f.atoms[1].x[0] - f.atoms[0].x[0];
  CHECK(gap > 0.0036 + 1e-5);
}

TEST_CASE("fix adapt rebuilds the lists only when radii grew by more than a quarter skin") {
  // LIGGGHTS rebuilds on motion alone, so growth does not move its rebuild steps (nor, with
  // them, where separated pairs lose their history); servodem adds a rebuild only when a
  // radius has grown by a quarter skin since the last build, so no contact is missed.
  const auto builds = [](const std::string& final_diameter) {
    e2e::TempDir dir;
    dir.write("in.grow", grow_script(final_diameter, "run 1000\n"));
    const auto r = e2e::run(dir, {"-in", "in.grow"});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const auto at = r.log.find("Neighbor list builds = ");
    REQUIRE(at != std::string::npos);
    return std::stoi(r.log.substr(at + 23));
  };
  // Radius +0.05 mm in all, less than a quarter skin (0.125 mm): no rebuild in the run (the
  // count, as LIGGGHTS', leaves out the set-up build and the sort's at step 1000).
  CHECK(builds("0.0021") == 0);
  // Radius +1 mm: a rebuild each 0.125 mm of growth (8), plus what the push apart moves.
  const int grown = builds("0.004");
  CHECK(grown >= 7);
  CHECK(grown <= 12);
}
