// A particle in free fall under fix gravity with nve/sphere: velocity Verlet is exact for a
// constant force, so z(t) = z0 + v0 t - g t²/2 holds to round-off at every printed step.
#include <doctest/doctest.h>
#include <cmath>

#include "e2e_support.h"

TEST_CASE("free fall matches z0 + v0 t - g t^2/2 to round-off") {
  e2e::TempDir dir;
  dir.write("in.fall", R"(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 -10 10 units box
create_box 1 box
create_atoms 1 single 0 0 1
set atom 1 diameter 0.01 density 2500 vz 2.0
fix grav all gravity 9.81 vector 0 0 -1
fix integ all nve/sphere
timestep 1e-3
variable z equal z[1]
variable vz equal vz[1]
thermo_style custom step time v_z v_vz
thermo_modify format float %.17g
thermo 1
run 500
)");
  const auto r = e2e::run(dir, {"-in", "in.fall"});
  REQUIRE(r.exit_code == 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& b = blocks[0];
  REQUIRE(b.rows.size() == 501);
  double worst = 0;
  for (const auto& row : b.rows) {
    const double t = row[1];
    const double z = 1.0 + 2.0 * t - 0.5 * 9.81 * t * t;
    const double vz = 2.0 - 9.81 * t;
    worst = std::max(worst, std::abs(row[2] - z));
    CHECK(row[3] == doctest::Approx(vz).epsilon(1e-12));
  }
  CHECK(worst < 1e-12);
}
