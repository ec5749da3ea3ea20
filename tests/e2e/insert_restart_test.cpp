// Insertion state (random generator, counters, rate carry, next step) goes into restart files:
// a stream run of 600 steps and a run of 300 + write_restart + a new process that reads it and
// runs 300 more print the same digits from step 300 on.
#include <doctest/doctest.h>

#include <map>
#include <sstream>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// Defined in both processes (LIGGGHTS redefines fixes after read_restart).
const std::string physics = R"(neighbor 0.001 bin
neigh_modify delay 0
)" + scenes::contact_block() +
                            R"(timestep 1e-5
fix grav all gravity 9.81 vector 0 0 -1
fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix face all mesh/surface/planar file face.stl type 1
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.001
fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.0013
fix pdd all particledistribution/discrete 32452843 2 pts1 0.5 pts2 0.5
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 500 particlerate 7777 &
    insert_every 70 overlapcheck yes vel constant 0 0 -1 insertion_face face extrude_length 0.01
fix integr all nve/sphere
thermo_style custom step atoms ke f_ins[1] f_ins[2]
thermo_modify format float %.17g
thermo 50
)";

const char* head = R"(atom_style granular
atom_modify map array
boundary f f f
units si
region domain block 0 0.05 0 0.05 0 0.1 units box
create_box 1 domain
)";

}  // namespace

TEST_CASE("insert/stream continues exactly through write_restart and read_restart") {
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  dir.write("in.full", std::string(head) + physics + "run 600\n");
  dir.write("in.first", std::string(head) + physics + "run 300\nwrite_restart state.rst\n");
  dir.write("in.second",
            std::string("atom_style granular\nread_restart state.rst\n") + physics + "run 300\n");
  const scenes::SplitRun split = scenes::run_split_at_restart(dir);
  const auto& ref = split.full;
  const auto& got = split.continued;
  int compared = 0;
  for (const auto& row : got) {
    const auto& step = row.first;  // not a structured binding: clang 14 cannot capture those
    const auto& line = row.second;
    auto it = ref.find(step);
    REQUIRE(it != ref.end());
    CHECK_MESSAGE(it->second == line, "step ", step, "\nreference: ", it->second,
                  "\ncontinued: ", line);
    ++compared;
  }
  CHECK(compared == 7);
  // Insertions happened after the restart (steps 351, 421, 491, 561).
  std::istringstream a(ref.at(300)), b(ref.at(600));
  long long s0 = 0, n300 = 0, n600 = 0;
  a >> s0 >> n300;
  b >> s0 >> n600;
  CHECK(n600 > n300);
}
