// The public reference scene shared/scenes/servo_plate, run unchanged, against the figures
// LIGGGHTS 3.8 gives there (its README states the tolerances servodem must meet).
#include <doctest/doctest.h>
#include <cmath>

#include "e2e_support.h"

TEST_CASE("servo_plate: the LIGGGHTS 3.8 reference scene runs unchanged and matches") {
  const std::string shared = e2e::shared_root();
  if (shared.empty()) {
    MESSAGE("shared/ not found beside the repository: scene test skipped");
    return;
  }
  e2e::TempDir dir;
  for (const char* f : {"in.servo_plate", "bed.data", "plate.stl"})
    std::filesystem::copy_file(shared + "/scenes/servo_plate/" + f, dir.path() / f);
  const auto r = e2e::run(dir, {"-in", "in.servo_plate"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& b = blocks[0];
  // Same columns as LIGGGHTS' table, named as LIGGGHTS names them (f_servo[3] → servo[3]).
  CHECK(b.columns == std::vector<std::string>{"Step", "Time", "Atoms", "KinEng", "servo[1]",
                                              "servo[2]", "servo[3]", "servo[7]", "servo[8]",
                                              "servo[9]"});
  REQUIRE(b.rows.size() == 201);
  const int fz = b.column("f_servo[3]"), zc = b.column("f_servo[9]");
  // First contact step: LIGGGHTS 2400, within ±2 %.
  double first_contact = -1;
  for (const auto& row : b.rows)
    if (row[fz] > 0) {
      first_contact = row[0];
      break;
    }
  CHECK(first_contact >= 2400 * 0.98);
  CHECK(first_contact <= 2400 * 1.02);
  // Settled wall height: mean over steps 10000-20000 within 40 µm of LIGGGHTS' 0.0293709 m.
  double sum = 0;
  int n = 0;
  for (const auto& row : b.rows)
    if (row[0] >= 10000) {
      sum += row[zc];
      ++n;
    }
  const double mean_height = sum / n;
  MESSAGE("settled height " << mean_height << " m (LIGGGHTS 0.0293709 m)");
  CHECK(std::abs(mean_height - 0.0293709) < 40e-6);
  // Force within 1 % of the 20 N target from the first step at 99 % on.
  bool reached = false;
  for (const auto& row : b.rows) {
    if (!reached && row[fz] >= 19.8) reached = true;
    if (reached)
      CHECK_MESSAGE(std::abs(row[fz] - 20.0) <= 0.2, "step " << row[0] << " force " << row[fz]);
  }
  CHECK(reached);
  // The wall never moves faster than vel_max = 0.5 m/s (100 steps of 2e-5 s between rows).
  for (std::size_t k = 1; k < b.rows.size(); ++k)
    CHECK(std::abs(b.rows[k][zc] - b.rows[k - 1][zc]) <= 0.5 * 100 * 2e-5 * (1 + 1e-12));
}
