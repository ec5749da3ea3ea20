// fix move: a run continued from a restart file reproduces the uninterrupted run in every
// digit (the definition step and the particles' origins are in the file), and a fix move
// defined again without a restart file starts its motion afresh (so the test can fail).
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

const char* box = R"X(atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box 1 box
neighbor 0.0002 bin
neigh_modify delay 0
create_atoms 1 single 0.0 0.0 0.001
create_atoms 1 single 0.0025 0.0 0.001
create_atoms 1 single -0.004 0.003 0.003
create_atoms 1 single 0.004 -0.004 0.002
set group all diameter 0.002 density 2500
group pusher id 1
group wiggler id 3
group spinner id 4
group free id 2 4
)X";

const char* physics = R"X(fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2e-6
fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix mv1 pusher move linear 0.1 0.0 NULL
fix mv2 wiggler move wiggle 0.001 NULL 0.0005 0.003
fix integr free nve/sphere
fix mv3 spinner move rotate 0.0 0.0 0.0 0.0 0.0 1.0 0.05
compute cm all com
thermo_style custom step atoms ke c_cm[1] c_cm[2] c_cm[3]
thermo_modify format float %.17g
thermo 100
)X";

}  // namespace

TEST_CASE("fix move: a run continued from a restart file is the uninterrupted run") {
  e2e::TempDir dir;
  dir.write("in.full", std::string(box) + physics + "run 2000\n");
  dir.write("in.first", std::string(box) + physics + "run 1000\nwrite_restart state.*\n");
  dir.write("in.second", std::string("read_restart state.1000\nneighbor 0.0002 bin\n"
                                     "neigh_modify delay 0\n") +
                             physics + "run 1000\n");
  // Without the restart file's state: the same fixes defined at step 1000 start from there.
  dir.write("in.fresh", std::string(box) + physics +
                            "run 1000\nunfix mv1\nfix mv1 pusher move linear 0.1 0.0 NULL\n"
                            "run 1000\n");
  const scenes::SplitRun split = scenes::run_split_at_restart(dir);
  const auto& ref = split.full;
  const auto& got = split.continued;
  REQUIRE(got.size() == 11);
  for (const auto& row : got) {
    const auto it = ref.find(row.first);
    REQUIRE(it != ref.end());
    CHECK_MESSAGE(it->second == row.second, "step ", row.first);
  }
  // Defined again without that state, the pusher starts afresh at step 1000: other rows.
  const auto fresh = e2e::run(dir, {"-in", "in.fresh", "-log", "log.fresh"});
  REQUIRE_MESSAGE(fresh.exit_code == 0, fresh.err);
  const auto moved = scenes::rows_by_step(dir.read("log.fresh"));
  CHECK(moved.at(2000) != ref.at(2000));
  // Both integrators act on the spinner, so LIGGGHTS' warning is given.
  CHECK(split.full_log.find("WARNING: One or more atoms are time integrated more than once") !=
        std::string::npos);
}
