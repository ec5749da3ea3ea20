// The run-time guard (issue 20): it stops a run where the integration is unstable or a
// particle passes through a wall or another particle, and nowhere else. Free fall faster than
// the skin per step and a hard bed pressed at a large time step run to the end (the same
// scenes are compared with LIGGGHTS in tests/liggghts/cases_guard.py); an impact at a time
// step that creates energy is warned about at run start.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// No thermo value is NaN or infinite, and no "nan" reaches the log.
void check_finite(const e2e::RunResult& r) {
  for (const auto& block : e2e::thermo_blocks(r.log))
    for (const auto& row : block.rows)
      for (double v : row) CHECK(std::isfinite(v));
  CHECK(r.log.find("nan") == std::string::npos);
}

e2e::RunResult run_script(const e2e::TempDir& dir, const std::string& script) {
  dir.write("in.x", script);
  return e2e::run(dir, {"-in", "in.x"});
}

/// The last row of the last thermo block.
std::vector<double> last_row(const e2e::RunResult& r) {
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(!blocks.empty());
  REQUIRE(!blocks.back().rows.empty());
  return blocks.back().rows.back();
}

/// One sphere (d 4 mm, ρ 2500) at `speed` [m/s] towards a floor of modulus `young` [Pa] (or,
/// with `pair`, towards an equal sphere at rest), hertz with history, time step `dt` [s].
std::string impact_script(double young, double speed, double dt, int steps, bool pair) {
  std::string s = "units si\natom_style granular\natom_modify map array\nboundary f f f\n";
  if (young < 5e6) s += "soft_particles yes\n";
  s += "region box block -0.01 0.01 -0.01 0.01 -0.05 0.05 units box\ncreate_box 1 box\n";
  s += "create_atoms 1 single 0 0 0.004\n";
  if (pair) s += "create_atoms 1 single 0 0 -0.0005\n";
  s += "set group all diameter 0.004 density 2500\nset atom 1 vz " + num(-speed) + "\n";
  s += scenes::contact_block({.young = num(young), .restitution = "0.5"});
  s += "timestep " + num(dt) + "\n";
  if (!pair) s += scenes::primitive_wall("zw", "zplane", "0.0");
  s += "fix integr all nve/sphere\ncompute zmin all reduce min z\n"
       "thermo_style custom step atoms ke c_zmin\nthermo_modify format float %.10g lost ignore\n"
       "thermo 1\nrun " +
       std::to_string(steps) + "\n";
  return s;
}

}  // namespace

TEST_CASE("guard: free fall of 1 m spheres at 10 % of the Rayleigh time runs to the end") {
  e2e::TempDir dir;
  dir.copy_from_repo("tests/liggghts/scenes/guard/in.freefall_large", "in.freefall_large");
  // The old guard's false alarm: gravity alone moves a sphere farther than the skin per step.
  const double dt = 0.0126, skin = 0.001;
  REQUIRE(9.81 * dt * dt > skin);
  const auto r = e2e::run(dir, {"-in", "in.freefall_large"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  check_finite(r);
  // Both spheres at rest on the floor at the Hertz overlap LIGGGHTS 3.8 also reaches.
  const auto row = last_row(r);
  CHECK(row[0] == 2000);
  CHECK(row[1] == 2);
  CHECK(row[3] == doctest::Approx(0.915465683).epsilon(1e-8));
  CHECK(r.err.find("WARNING") == std::string::npos);
}

TEST_CASE("guard: a hard bed (E 1e10 Pa, dt 1e-4 s) pressed to 1e9 N runs to the target") {
  e2e::TempDir dir;
  dir.copy_from_repo("tests/liggghts/scenes/guard/in.pressing_hard", "in.pressing_hard");
  dir.copy_from_repo("tests/liggghts/scenes/guard/plate.stl", "plate.stl");
  const auto r = e2e::run(dir, {"-in", "in.pressing_hard"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  check_finite(r);
  const auto row = last_row(r);
  CHECK(row[0] == 24000);
  CHECK(row[1] == 48);
  // The servo force within 1 % of its target (LIGGGHTS 3.8: 9.9367036e+08 N at this step).
  CHECK(row[4] == doctest::Approx(9.9367036e+08).epsilon(1e-6));
}

TEST_CASE("guard: the same bed pressed towards 4e10 N stops where spheres pass through") {
  e2e::TempDir dir;
  dir.copy_from_repo("tests/liggghts/scenes/guard/in.pressing_hard", "in.pressing_hard");
  dir.copy_from_repo("tests/liggghts/scenes/guard/plate.stl", "plate.stl");
  const auto r = e2e::run(
      dir, {"-in", "in.pressing_hard", "-var", "target", "-4e10", "-var", "npress", "60000"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 4);
  check_finite(r);
  CHECK(r.err.find(" pass through each other at step ") != std::string::npos);
  CHECK(r.err.find("is beyond the smaller radius 0.245 m") != std::string::npos);
}

TEST_CASE("guard: a contact beyond velocity Verlet's stability limit stops the run") {
  // Two spheres at rest, overlapping by 0.4 mm, at twice the Rayleigh time (E 5 MPa): their
  // contact's ω·dt is 3.5, beyond 2, so it would gain energy every step.
  e2e::TempDir dir;
  std::string s = impact_script(5e6, 0.0, 2.0 * 2.519e-4, 50, true);
  const std::string second = "create_atoms 1 single 0 0 -0.0005\n";
  REQUIRE(s.find(second) != std::string::npos);
  s.replace(s.find(second), second.size(), "create_atoms 1 single 0 0 0.0004\n");
  const auto r = run_script(dir, s);
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 4);
  check_finite(r);
  CHECK(r.err.find("error: the contact of particles 1 and 2 is unstable at step 0: its normal "
                   "stiffness kn = ") != std::string::npos);
  CHECK(r.err.find("is beyond velocity Verlet's stability limit 2·sqrt(m*/kn) = ") !=
        std::string::npos);
  CHECK(r.err.find("Lower the time step (to about ") != std::string::npos);
}

TEST_CASE("guard: a sphere at 1000 m/s into a 5 MPa wall is stopped as passing through it") {
  e2e::TempDir dir;
  const auto r = run_script(dir, impact_script(5e6, 1000.0, 1e-6, 40, false));
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 4);
  check_finite(r);
  CHECK(r.err.find("error: particle 1 passed through wall zw at step 5: its centre crossed the "
                   "wall surface (an overlap beyond its radius 0.002 m)") != std::string::npos);
  CHECK(r.err.find("use a stiffer material (youngsModulus)") != std::string::npos);
}

TEST_CASE("guard: a sphere soft enough to pass through (E 1e5 Pa, 5 m/s) is stopped") {
  SUBCASE("into a wall") {
    e2e::TempDir dir;
    const auto r = run_script(dir, impact_script(1e5, 5.0, 1e-5, 400, false));
    INFO(r.out, r.err);
    REQUIRE(r.exit_code == 4);
    check_finite(r);
    CHECK(r.err.find("error: particle 1 passed through wall zw at step ") != std::string::npos);
  }
  SUBCASE("into another sphere") {
    e2e::TempDir dir;
    const auto r = run_script(dir, impact_script(1e5, 5.0, 1e-5, 400, true));
    INFO(r.out, r.err);
    REQUIRE(r.exit_code == 4);
    check_finite(r);
    CHECK(r.err.find("error: particles 1 and 2 pass through each other at step ") !=
          std::string::npos);
  }
}

TEST_CASE("guard: an impact at the Rayleigh time that creates energy is warned about") {
  // e = 0.5 at dt = t_R: the integrator returns the sphere faster than it came (e_eff > 1).
  e2e::TempDir dir;
  const auto r = run_script(dir, impact_script(5e6, 1.0, 2.519e-4, 1, true));
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("Restitution at this time step (head-on, 2 m/s): type 1-1 e 0.5 gives ") !=
        std::string::npos);
  const std::string screen = r.out + r.err;
  CHECK(screen.find("faster than it came, the integration creates energy in the contact") !=
        std::string::npos);
  CHECK(screen.find("A time step of ") != std::string::npos);
}

TEST_CASE("guard: rebuilds on the first step neigh_modify delay lets the check look are warned") {
  // The free fall of the large spheres with `neigh_modify delay 10`: they move past half the
  // skin every step, so the check that waits 10 steps after each build comes late.
  e2e::TempDir dir;
  dir.copy_from_repo("tests/liggghts/scenes/guard/in.freefall_large", "in.freefall_large");
  std::string s = dir.read("in.freefall_large");
  const std::string run = "run\t\t${nsteps}";
  REQUIRE(s.find(run) != std::string::npos);
  s.insert(s.find(run), "neigh_modify delay 10\n");
  dir.write("in.delay", s);
  const auto r = e2e::run(dir, {"-in", "in.delay", "-var", "nsteps", "100"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const std::string screen = r.out + r.err;
  CHECK(screen.find("neighbour list builds in this run came on the first step that neigh_modify "
                    "delay 10 every 1 let the half-skin check look") != std::string::npos);
  CHECK(screen.find("Use neigh_modify delay 0 every 1 check yes, or a larger skin") !=
        std::string::npos);
}
