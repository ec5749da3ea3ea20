// fix ave/time: the averages of known sequences (the step number through a variable), the
// file layout, and the rules on when its output may be read.
#include <doctest/doctest.h>

#include "e2e_support.h"

namespace {
const char* const head = R"(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 -1 1 units box
create_box 1 box
create_atoms 1 single 0 0 0
set atom 1 diameter 0.01 density 2500
fix integ all nve/sphere
variable s equal step
)";
}  // namespace

TEST_CASE("fix ave/time: samples Nrepeat steps Nevery apart ending on multiples of Nfreq") {
  e2e::TempDir dir;
  dir.write("in.ave", std::string(head) + R"(fix a all ave/time 2 3 10 v_s file a.txt
fix r all ave/time 5 1 5 v_s ave running
fix w all ave/time 1 2 10 v_s ave window 2 start 20
thermo_style custom step f_a f_r f_w
thermo 10
run 42
)");
  const auto r = e2e::run(dir, {"-in", "in.ave"});
  REQUIRE(r.exit_code == 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& rows = blocks[0].rows;
  REQUIRE(rows.size() == 6);  // 0 10 20 30 40 42
  // a: steps 6 8 10 → 8, then 18 → 28 …; 0 before the first.
  CHECK(rows[0][1] == 0.0);
  CHECK(rows[1][1] == 8.0);
  CHECK(rows[4][1] == 38.0);
  CHECK(rows[5][1] == 38.0);  // the last step prints the last average
  // r: running mean of the steps 0, 5, 10, … (Nrepeat 1 samples step 0 itself).
  CHECK(rows[0][2] == 0.0);
  CHECK(rows[2][2] == doctest::Approx(10.0));  // (0+5+10+15+20)/5
  CHECK(rows[4][2] == doctest::Approx(20.0));
  // w: nothing before start 20; blocks (19,20) and (29,30), then a window of two.
  CHECK(rows[1][3] == 0.0);
  CHECK(rows[2][3] == 19.5);
  CHECK(rows[3][3] == doctest::Approx((19.5 + 29.5) / 2));
  CHECK(rows[4][3] == doctest::Approx((29.5 + 39.5) / 2));
  CHECK(dir.read("a.txt") ==
        "# Time-averaged data for fix a\n# TimeStep v_s\n10 8\n20 18\n30 28\n40 38\n");
}

TEST_CASE("fix ave/time: thermo and variables read it only on multiples of Nfreq") {
  e2e::TempDir dir;
  dir.write("in.thermo", std::string(head) + R"(fix a all ave/time 1 1 10 v_s
thermo_style custom step f_a
thermo 5
run 10
)");
  auto r = e2e::run(dir, {"-in", "in.thermo"});
  CHECK(r.exit_code != 0);
  CHECK_MESSAGE(r.err.find("in.thermo:11:26: error: thermo and fix 'a' are not computed at "
                           "compatible times: thermo every 5 steps, the fix's output is valid "
                           "every 10") != std::string::npos,
                r.err);
  dir.write("in.var", std::string(head) + R"(fix a all ave/time 1 1 10 v_s
variable x equal f_a
run 5
print "${x}"
)");
  r = e2e::run(dir, {"-in", "in.var"});
  CHECK(r.exit_code != 0);
  CHECK_MESSAGE(r.err.find("fix 'a' in a variable is not computed at a compatible time: its "
                           "output is valid every 10 steps, this is step 5") != std::string::npos,
                r.err);
  dir.write("in.freq", std::string(head) + "fix a all ave/time 3 4 10 v_s\n");
  r = e2e::run(dir, {"-in", "in.freq"});
  CHECK(r.exit_code != 0);
  CHECK_MESSAGE(r.err.find("Nfreq (10) must be a multiple of Nevery (3)") != std::string::npos,
                r.err);
}
