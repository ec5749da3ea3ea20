// The pair force pass exists twice: two lanes (SSE2, any x86-64) and four (AVX2, chosen at run
// time). SERVODEM_PAIR_KERNEL=portable picks the first; both must print the same digits, for
// every path of the pass: history or none, rolling torques, cohesion, a periodic box, a fix
// freeze's effective mass, the per-particle virial, the guard's sampled steps, and blocks of
// contacts that do not fill the four lanes.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

/// Runs `script` with the given kernel (nullptr: the default choice) and returns its thermo rows.
std::string thermo_rows(const std::string& script, const char* kernel) {
  e2e::TempDir dir;
  dir.write("in.x", script);
  if (kernel)
    setenv("SERVODEM_PAIR_KERNEL", kernel, 1);
  else
    unsetenv("SERVODEM_PAIR_KERNEL");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  unsetenv("SERVODEM_PAIR_KERNEL");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  std::string rows;
  for (const std::string& line : e2e::thermo_row_lines(r.out)) rows += line + "\n";
  return rows;
}

/// A bed of two sizes packed at the bottom of a box (periodic in x and y when asked), with the pair
/// model `model`; thermo prints kinetic energy, the sum of forces and torques, and the
/// `v_extra` (0 unless `extra`, given after a first step, redefines it), each with 16 digits.
std::string bed(const std::string& model, bool periodic, const std::string& extra = "") {
  return std::string("atom_style granular\natom_modify map array\nunits si\n") +
         (periodic ? "boundary p p f\n" : "boundary f f f\n") +
         "newton off\ncommunicate single vel yes\n"
         "region box block -0.01 0.01 -0.01 0.01 0 0.03 units box\n"
         "create_box 2 box\n"
         "neighbor 0.0004 bin\nneigh_modify delay 0\n"
         "fix m1 all property/global youngsModulus peratomtype 5.e6 8.e6\n"
         "fix m2 all property/global poissonsRatio peratomtype 0.45 0.3\n"
         "fix m3 all property/global coefficientRestitution peratomtypepair 2 0.4 0.5 0.5 0.6\n"
         "fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.3 0.3 0.4\n"
         "fix m5 all property/global coefficientRollingFriction peratomtypepair 2 0.1 0.2 0.2 "
         "0.05\n"
         "fix m6 all property/global cohesionEnergyDensity peratomtypepair 2 3000 2000 2000 "
         "1000\n"
         "fix m7 all property/global characteristicVelocity scalar 0.5\n"
         "pair_style gran " +
         model +
         "\npair_coeff * *\ntimestep 5.e-6\n"
         "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n"
         "fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0\n"
         "fix integr all nve/sphere\n"
         "fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 "
         "radius constant 0.0008\n"
         "fix pts2 all particletemplate/sphere 15485867 atom_type 2 density constant 2000 "
         "radius constant 0.0011\n"
         "fix pdd all particledistribution/discrete 32452843 2 pts1 0.5 pts2 0.5\n"
         "region low block -0.01 0.01 -0.01 0.01 0 0.008 units box\n"
         "fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once "
         "overlapcheck yes all_in yes volumefraction_region 0.45 region low\n"
         "variable extra equal 0\n"
         "compute rke all erotate/sphere\n"
         "compute fsum all reduce sum fx fy fz\n"
         "compute tsum all reduce sum tqx tqy tqz\n"
         "thermo_style custom step atoms ke c_rke c_fsum[1] c_fsum[3] c_tsum[1] c_tsum[2] "
         "v_extra\n"
         "thermo_modify format float %.16g\n"
         "run 1\n" +
         extra +
         "thermo 250\n"
         "run 3000\n";
}

void check_same(const std::string& script) {
  const std::string portable = thermo_rows(script, "portable");
  const std::string chosen = thermo_rows(script, nullptr);
  CHECK(portable.size() > 100);
  CHECK(portable == chosen);
}

}  // namespace

TEST_CASE("pair kernels: hertz with history, two types, the same digits in both") {
  check_same(bed("model hertz tangential history", false));
}

TEST_CASE("pair kernels: hooke, rolling friction epsd2, cohesion, periodic, the same digits") {
  check_same(bed("model hooke tangential history rolling_friction epsd2 cohesion sjkr", true));
}

TEST_CASE("pair kernels: no history, cdt rolling, frozen particles, stress/atom, the same digits") {
  check_same(bed("model hertz tangential no_history rolling_friction cdt", true,
                 "region corner block -0.01 -0.004 -0.01 0.01 0 0.004 units box\n"
                 "group low region corner\nfix fr low freeze\n"
                 "compute st all stress/atom\ncompute sx all reduce sum c_st[1] c_st[3]\n"
                 "variable extra equal c_sx[1]+c_sx[2]\n"));
}

TEST_CASE("pair kernels: frictionless hertz, the same digits (no torques added)") {
  check_same(bed("model hertz tangential off", false));
}
