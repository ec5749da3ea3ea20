// The script side of the /stiffness models, epsd3 and sjkr2: their words, the settings only
// hooke/stiffness has, and what is missing, as located errors.
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"

namespace {

const std::string box = R"X(units si
atom_style granular
atom_modify map array
boundary f f f
region box block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box 1 box
create_atoms 1 single 0 0 0.001
set group all diameter 0.002 density 2500
fix integr all nve/sphere
)X";

// Runs `box + text + run 1` and returns the exit code and standard error.
e2e::RunResult run_with(const std::string& text) {
  e2e::TempDir dir;
  dir.write("in.x", box + text + "run 1\n");
  return e2e::run(dir, {"-in", "in.x", "-log", "none"});
}

}  // namespace

TEST_CASE("absolute_damping belongs to hooke/stiffness: elsewhere it is an error at the word") {
  const auto r = run_with("pair_style gran model hertz/stiffness absolute_damping on\n");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("in.x:10:39: error: absolute_damping is a setting of model hooke/stiffness "
                   "only\npair_style gran model hertz/stiffness absolute_damping on\n"
                   "                                      ^~~~~~~~~~~~~~~~\n") !=
        std::string::npos);
  const auto w =
      run_with("fix w all wall/gran model hertz absolute_damping on primitive type 1 zplane 0\n");
  CHECK(w.exit_code == 2);
  CHECK(w.err.find("absolute_damping is a setting of model hooke/stiffness only") !=
        std::string::npos);
}

TEST_CASE("the /stiffness models name the missing property, by its absolute_damping name") {
  const std::string props =
      "fix k1 all property/global kn peratomtypepair 1 2000\n"
      "fix k2 all property/global kt peratomtypepair 1 1000\n";
  const auto r =
      run_with(props + "pair_style gran model hooke/stiffness tangential off\npair_coeff * *\n");
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("could not find a fix property/global storing 'gamman' as requested by "
                   "pair_style gran") != std::string::npos);
  const auto a = run_with(props +
                          "pair_style gran model hooke/stiffness tangential off absolute_damping "
                          "on\npair_coeff * *\n");
  CHECK(a.err.find("storing 'gamman_abs'") != std::string::npos);
  // With all four it runs, with no youngsModulus, poissonsRatio or coefficientRestitution.
  const auto ok = run_with(props +
                           "fix k3 all property/global gamman_abs peratomtypepair 1 0.01\n"
                           "fix k4 all property/global gammat_abs peratomtypepair 1 0.01\n"
                           "pair_style gran model hooke/stiffness tangential off absolute_damping "
                           "on\npair_coeff * *\n");
  CAPTURE(ok.err);
  CHECK(ok.exit_code == 0);
}

TEST_CASE("epsd3 needs rollingStiffness >= 1 in SI, epsd and epsd3 the rolling damping") {
  const std::string materials =
      "fix m1 all property/global youngsModulus peratomtype 5e7\n"
      "fix m2 all property/global poissonsRatio peratomtype 0.3\n"
      "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.7\n"
      "fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.2\n";
  const std::string pair =
      "pair_style gran model hertz tangential off rolling_friction epsd3\npair_coeff * *\n";
  CHECK(run_with(materials + pair).err.find("'coefficientRollingViscousDamping'") !=
        std::string::npos);
  const std::string damping =
      "fix m6 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.3\n";
  CHECK(run_with(materials + damping + pair).err.find("'rollingStiffness'") != std::string::npos);
  const auto low = run_with(materials + damping +
                            "fix m7 all property/global rollingStiffness scalar 0.5\n" + pair);
  CHECK(low.err.find("rollingStiffness >= 1 required for SI units (have 0.5)") !=
        std::string::npos);
  const auto ok = run_with(materials + damping +
                           "fix m7 all property/global rollingStiffness scalar 1.5\n" + pair);
  CAPTURE(ok.err);
  CHECK(ok.exit_code == 0);
  CHECK(run_with(materials + damping +
                 "pair_style gran model hertz tangential off rolling_friction epsd cohesion "
                 "sjkr2\npair_coeff * *\n")
            .err.find("'cohesionEnergyDensity'") != std::string::npos);
}
