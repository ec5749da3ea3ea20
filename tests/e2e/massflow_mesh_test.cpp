// fix massflow/mesh: the counts of the compatibility scene (tests/liggghts/scenes/massflow,
// where LIGGGHTS 3.8 prints the same digits), a restart in the middle of the crossing that
// continues the uninterrupted run in every digit, and the located errors of its line.
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

const char* const head = R"X(atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data particles.data
)X";

const char* const physics = R"X(neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.95
fix m4 all property/global coefficientFriction peratomtypepair 1 0.0
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix floor all wall/gran model hertz tangential history primitive type 1 zplane -0.08
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
fix plane all mesh/surface file plane.stl type 1
fix once all massflow/mesh mesh plane vec_side 0 0 -1 count once
fix multi all massflow/mesh mesh plane vec_side 0 0 -1 count multiple
thermo_style custom step f_once[1] f_once[2] f_once[3] f_once[4] f_multi[2]
thermo_modify format float %.17g
thermo 500
)X";

void copy_scene(const e2e::TempDir& dir) {
  dir.copy_from_repo("tests/liggghts/scenes/massflow/plane.stl", "plane.stl");
  dir.copy_from_repo("tests/liggghts/scenes/massflow/particles.data", "particles.data");
}

}  // namespace

TEST_CASE("massflow/mesh counts each sphere once at its first crossing, and again with multiple") {
  e2e::TempDir dir;
  copy_scene(dir);
  dir.write("in.m", std::string(head) + physics + "run 30000\n");
  const auto r = e2e::run(dir, {"-in", "in.m"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& last = blocks[0].rows.back();
  // 50 spheres of 3 mm and 50 of 4 mm at 2500 kg/m^3 have crossed downwards.
  const double mass = 2500 * M_PI / 6 * 50 * (27e-9 + 64e-9);
  CHECK(last[static_cast<std::size_t>(blocks[0].column("f_once[1]"))] ==
        doctest::Approx(mass).epsilon(1e-12));
  CHECK(last[static_cast<std::size_t>(blocks[0].column("f_once[2]"))] == 100);
  // By step 30000 every sphere has bounced on the floor and 20 have fallen through again.
  CHECK(last[static_cast<std::size_t>(blocks[0].column("f_multi[2]"))] == 120);
  // The rates are the mass and count of the last 500 steps per 5 ms: none crossed then.
  CHECK(last[static_cast<std::size_t>(blocks[0].column("f_once[3]"))] == 0);
  // During the fall they were not: the count rate times the window is whole spheres.
  bool rate_seen = false;
  for (const auto& row : blocks[0].rows) {
    const double rate = row[static_cast<std::size_t>(blocks[0].column("f_once[4]"))];
    if (rate == 0) continue;
    rate_seen = true;
    CHECK(rate * 500 * 1e-5 == doctest::Approx(std::round(rate * 500 * 1e-5)));
  }
  CHECK(rate_seen);
}

TEST_CASE("massflow/mesh continued from a restart file counts as the uninterrupted run") {
  e2e::TempDir dir;
  copy_scene(dir);
  // Step 6000 is in the middle of the crossing: some spheres are counted, some tracked.
  dir.write("in.full", std::string(head) + physics + "run 12000\n");
  dir.write("in.first", std::string(head) + physics + "run 6000\nwrite_restart state.*\n");
  dir.write("in.second",
            std::string("atom_style granular\nread_restart state.6000\n") + physics + "run 6000\n");
  const scenes::SplitRun split = scenes::run_split_at_restart(dir);
  const auto& ref = split.full;
  const auto& got = split.continued;
  REQUIRE(got.size() == 13);
  for (const auto& row : got) {
    CAPTURE(row.first);
    REQUIRE(ref.count(row.first) == 1);
    CHECK(ref.at(row.first) == row.second);
  }
}

TEST_CASE("massflow/mesh errors point at the word of the fix line") {
  struct Bad {
    const char* line;
    const char* message;
    int exit_code = 2;  // 2: at the command; 3: at the run's setup
  };
  const Bad cases[] = {
      {"fix f all massflow/mesh mesh plane count once",
       "in.m:23:11: error: expecting keyword 'vec_side'"},
      {"fix f all massflow/mesh mesh nomesh vec_side 0 0 -1",
       "in.m:23:30: error: fix mesh ID 'nomesh' does not exist"},
      {"fix f all massflow/mesh mesh plane inside_out point_at_outlet 0 0 -1 count once",
       "in.m:23:36: error: the setting 'inside_out' has no meaning in case you do not use "
       "'point_at_outlet'"},
      {"fix f all massflow/mesh mesh plane point_at_outlet 0 0 -1",
       "in.m:23:11: error: setting 'point_at_outlet' requires 'count once'"},
      {"fix f all massflow/mesh mesh plane vec_side 0 0 -1 screen yes",
       "in.m:23:59: error: massflow/mesh screen yes is not in servodem: it would print inside "
       "the thermo table; use 'file'"},
      {"fix f all massflow/mesh mesh plane vec_side 1 0 0\nrun 1",
       "in.m:23:1: error: fix f massflow/mesh: need to change 'vec_side', it is currently in or "
       "too close to the mesh plane",
       3},
  };
  for (const Bad& c : cases) {
    CAPTURE(c.line);
    e2e::TempDir dir;
    copy_scene(dir);
    const std::string script = std::string(head) + physics;
    // The physics without its massflow lines, so the bad line is line 21.
    std::string base;
    std::istringstream in(script);
    for (std::string l; std::getline(in, l);)
      if (l.find("massflow") == std::string::npos && l.find("thermo_style") == std::string::npos)
        base += l + "\n";
    dir.write("in.m", base + c.line + "\n");
    const auto r = e2e::run(dir, {"-in", "in.m", "-log", "none"});
    CHECK(r.exit_code == c.exit_code);
    CHECK(r.err.rfind(c.message, 0) == 0);
    if (r.err.rfind(c.message, 0) != 0) MESSAGE(r.err);
  }
}
