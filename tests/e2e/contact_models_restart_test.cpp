// The epsd/epsd3 rolling springs keep a torque per contact: a run of 2N steps and a run of N
// steps, a restart file and N more steps in a new process print the same rows in every digit,
// with sjkr2 cohesion and a hooke/stiffness floor in the same scene (the four spheres of the
// compatibility suite's contact scenes, touching each other and the floor by the restart).
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

const std::string physics = R"X(include materials.inc
fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.2
fix m6 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.3
fix m7 all property/global rollingStiffness scalar 1.6
fix m8 all property/global cohesionEnergyDensity peratomtypepair 1 1e5
fix m9 all property/global kn peratomtypepair 1 3000
fix m10 all property/global kt peratomtypepair 1 1200
fix m11 all property/global gamman_abs peratomtypepair 1 0.02
fix m12 all property/global gammat_abs peratomtypepair 1 0.01
pair_style gran model hertz tangential history cohesion sjkr2 rolling_friction epsd
pair_coeff * *
fix floor all wall/gran model hooke/stiffness tangential history rolling_friction epsd3 primitive type 1 zplane 0.0 absolute_damping on
timestep 5e-7
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
compute rot all erotate/sphere
thermo_style custom step atoms ke c_rot
thermo_modify format float %.17g
thermo 200
)X";

}  // namespace

TEST_CASE("restart: epsd and epsd3 rolling torques continue exactly across a restart file") {
  e2e::TempDir dir;
  for (const char* f : {"bodies.inc", "materials.inc"})
    dir.copy_from_repo(std::string("tests/liggghts/scenes/contact/") + f);
  // Without the spatial sort: it reorders the particles every 1000 steps, and a restarted run
  // sums the thermo energies in another order (last-digit differences, the state the same).
  std::string bodies = dir.read("bodies.inc");
  const std::string map_line = "atom_modify\tmap array\n";
  REQUIRE(bodies.find(map_line) != std::string::npos);
  bodies.replace(bodies.find(map_line), map_line.size(), "atom_modify\tmap array sort 0 0.0\n");
  dir.write("bodies.inc", bodies);
  dir.write("in.full", "include bodies.inc\n" + physics + "run 4800\n");
  dir.write("in.first", "include bodies.inc\n" + physics + "run 2400\nwrite_restart s.rst\n");
  dir.write("in.second", scenes::tail("s.rst", physics) + "run 2400\n");
  const scenes::SplitRun split = scenes::run_split_at_restart(dir);
  const auto& ref = split.full;
  const auto& got = split.continued;
  int compared = 0;
  for (const auto& row : got) {
    auto it = ref.find(row.first);
    REQUIRE(it != ref.end());
    CHECK_MESSAGE(it->second == row.second, "step ", row.first);
    ++compared;
  }
  CHECK(compared == 13);
}
