// compute pe with fix_modify GRAVITY energy yes, and compute temp: in free fall velocity Verlet
// conserves ke + pe exactly (up to round-off), and the keywords LIGGGHTS 3.8 lacks name the
// computes that do their job.
#include <doctest/doctest.h>
#include <cmath>

#include "e2e_support.h"

TEST_CASE("compute pe: ke + gravity's potential energy is conserved in free fall") {
  e2e::TempDir dir;
  dir.write("in.fall", R"(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 -10 10 units box
create_box 1 box
create_atoms 1 single 0 0 1
create_atoms 1 single 0.5 0 2
set atom 1 diameter 0.01 density 2500 vz 2.0 vx 0.5
set atom 2 diameter 0.02 density 2000 vz -1.0
fix grav all gravity 9.81 vector 0 0 -1
fix_modify grav energy yes
fix integ all nve/sphere
timestep 1e-3
compute p all pe
compute t all temp
variable e equal ke+c_p
thermo_style custom step ke c_p v_e c_t
thermo_modify format float %.17g
thermo 10
run 500
)");
  const auto r = e2e::run(dir, {"-in", "in.fall"});
  REQUIRE(r.exit_code == 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& b = blocks[0];
  REQUIRE(b.rows.size() == 51);
  const double m1 = 2500 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);  // [kg]
  const double m2 = 2000 * 4.0 / 3.0 * M_PI * std::pow(0.01, 3);   // [kg]
  // Step 0: pe = Σ m g z, ke = ½ Σ m v².
  CHECK(b.rows[0][2] == doctest::Approx(9.81 * (m1 * 1.0 + m2 * 2.0)).epsilon(1e-14));
  const double e0 = b.rows[0][3];
  CHECK(e0 == doctest::Approx(0.5 * (m1 * 4.25 + m2 * 1.0) + b.rows[0][2]).epsilon(1e-14));
  const double kb = 1.3806504e-23;  // [J/K]
  for (const auto& row : b.rows) {
    // Exact for a constant force: each step's kinetic gain m v·g dt + ½ m g² dt² is the
    // potential energy's loss.
    CHECK(row[3] == doctest::Approx(e0).epsilon(1e-12));
    // temp: 2 ke / ((3 N - 3) k_B) with N = 2.
    CHECK(row[4] == doctest::Approx(2 * row[1] / (3 * kb)).epsilon(1e-12));
  }
  // The particles fell: the energy moved from pe to ke.
  CHECK(b.rows.back()[1] > 10 * b.rows[0][1]);
}

TEST_CASE("compute pe: without fix_modify energy gravity adds nothing, group must be all") {
  e2e::TempDir dir;
  dir.write("in.pe", R"(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 -10 10 units box
create_box 1 box
create_atoms 1 single 0 0 1
set atom 1 diameter 0.01 density 2500
fix grav all gravity 9.81 vector 0 0 -1
compute p all pe
thermo_style custom step c_p f_grav
run 0
group one id 1
compute q one pe
)");
  const auto r = e2e::run(dir, {"-in", "in.pe"});
  CHECK(r.exit_code != 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  CHECK(blocks[0].rows.at(0)[1] == 0.0);
  CHECK(blocks[0].rows.at(0)[2] > 0.0);  // f_grav: the potential energy all the same
  CHECK(r.err.find("in.pe:13:15: error: compute pe must use group all") != std::string::npos);
}

TEST_CASE("thermo pe, etotal, temp, press: LIGGGHTS 3.8 has none, the error names computes") {
  e2e::TempDir dir;
  const char* const head = R"(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 -1 1 units box
create_box 1 box
)";
  const std::pair<const char*, const char*> cases[] = {
      {"pe", "use c_ID of `compute ID all pe`"},
      {"etotal", "use a variable `equal ke+c_ID` with `compute ID all pe`"},
      {"temp", "use c_ID of `compute ID all temp`"},
      {"press", "sum the columns of `compute ID all stress/atom` with compute reduce"},
  };
  for (const auto& c : cases) {
    dir.write("in.k", std::string(head) + "thermo_style custom step " + c.first + "\n");
    const auto r = e2e::run(dir, {"-in", "in.k"});
    CHECK(r.exit_code != 0);
    const std::string expected =
        std::string("in.k:6:26: error: unknown thermo keyword '") + c.first +
        "'; LIGGGHTS 3.8 has no such keyword for granular scripts: " + c.second;
    CHECK_MESSAGE(r.err.find(expected) != std::string::npos, r.err);
  }
}
