// The servo wall's behaviour through scripts: saturation with a positive target, stages,
// the skin bound, and robustness at extreme gains.
#include <doctest/doctest.h>
#include <cmath>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// A small bed: 4x4x3 spheres on a floor, a square plate above them. `servo` is the servo line.
std::string scene(const std::string& servo, const std::string& after = "",
                  const std::string& steps = "3000") {
  std::string s = R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
variable i loop 4
label li
variable j loop 4
label lj
variable k loop 3
label lk
variable x equal -0.015+(${i}-1)*0.01
variable y equal -0.015+(${j}-1)*0.01
variable z equal 0.0045+(${k}-1)*0.009
create_atoms 1 single ${x} ${y} ${z}
next k
jump SELF lk
next j
jump SELF lj
next i
jump SELF li
)";
  s += scenes::servo_bed_settle();
  s += servo + "\n";
  s += scenes::servo_wall;
  s += "thermo_style custom step f_servo[3] f_servo[9] f_servo[13]\n";
  s += "thermo_modify format float %.10g\nthermo 10\n";
  s += after.empty() ? ("run " + steps + "\n") : after;
  return s;
}

e2e::ThermoBlock last_block(const e2e::RunResult& r) {
  auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(!blocks.empty());
  return blocks.back();
}

}  // namespace

TEST_CASE("servo: a positive target with ki > 0 does not reverse after saturation") {
  // axis 0 0 -1 with target +2: the wall moves down towards the bed. LIGGGHTS' anti-windup
  // uses the signed set point here and reverses at nearly vel_max after the first clamp.
  e2e::TempDir dir;
  dir.write("plate.stl", scenes::servo_bed_plate_stl);
  dir.write("in.s", scene("fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 "
                          "0.029 ctrlPV force "
                          "axis 0 0 -1 target_val 2 vel_max 0.2 kp 5 ki 50",
                          "", "400"));
  const auto r = e2e::run(dir, {"-in", "in.s"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto b = last_block(r);
  const int u = b.column("f_servo[13]"), fz = b.column("f_servo[3]");
  int saturated_rows = 0;
  for (std::size_t k = 1; k < b.rows.size(); ++k) {
    if (b.rows[k][fz] != 0) break;  // free flight only
    // The velocity along the axis stays at +vel_max (towards the bed), never reverses.
    CHECK(b.rows[k][u] == doctest::Approx(0.2));
    ++saturated_rows;
  }
  CHECK(saturated_rows > 5);
}

TEST_CASE("servo: stop holds the wall still with zero velocity, a new target settles") {
  e2e::TempDir dir;
  dir.write("plate.stl", scenes::servo_bed_plate_stl);
  const std::string stages = R"(run 4000
fix_modify servo integrate stop
run 500
fix_modify servo integrate start servo/target_val -3
run 8000
)";
  dir.write("in.s", scene("fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 "
                          "0.029 ctrlPV force "
                          "axis 0 0 1 target_val -1.5 vel_max 0.2 kp 0.5",
                          stages));
  const auto r = e2e::run(dir, {"-in", "in.s"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 4);
  const auto& hold = blocks[2];
  const int z = hold.column("f_servo[9]"), u = hold.column("f_servo[13]"),
            fz = hold.column("f_servo[3]");
  for (const auto& row : hold.rows) {
    CHECK(row[z] == hold.rows.front()[z]);
    CHECK(row[u] == 0.0);
  }
  CHECK(blocks[1].rows.back()[fz] == doctest::Approx(1.5).epsilon(0.02));
  CHECK(blocks[3].rows.back()[fz] == doctest::Approx(3.0).epsilon(0.02));
}

TEST_CASE("servo: vel_max just under skin/(2 dt) runs, at the bound it is a setup error") {
  // skin 0.002 m, dt 2e-5 s: the bound is 50 m/s.
  e2e::TempDir dir;
  dir.write("plate.stl", scenes::servo_bed_plate_stl);
  dir.write("in.ok", scene("fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 "
                           "0.029 ctrlPV force "
                           "axis 0 0 1 target_val -1 vel_max 49.99 kp 0.001",
                           "", "50"));
  const auto ok = e2e::run(dir, {"-in", "in.ok", "-log", "none"});
  CHECK_MESSAGE(ok.exit_code == 0, ok.err);
  dir.write("in.bad", scene("fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 "
                            "0.029 ctrlPV force "
                            "axis 0 0 1 target_val -1 vel_max 50 kp 0.001",
                            "", "50"));
  const auto bad = e2e::run(dir, {"-in", "in.bad", "-log", "none"});
  CHECK(bad.exit_code == 3);
  CHECK(
      bad.err.find(
          "error: fix servo mesh/surface/stress/servo: vel_max = 50 must be below skin/(2*dt) = 50 "
          "(skin 0.002, dt 2e-05)") != std::string::npos);
}

TEST_CASE("servo: a gain 1000x too high oscillates within vel_max and never gives NaN") {
  e2e::TempDir dir;
  dir.write("plate.stl", scenes::servo_bed_plate_stl);
  dir.write("in.s", scene("fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 "
                          "0.029 ctrlPV force "
                          "axis 0 0 1 target_val -1.5 vel_max 0.2 kp 500",
                          "", "3000"));
  const auto r = e2e::run(dir, {"-in", "in.s"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto b = last_block(r);
  const int u = b.column("f_servo[13]"), fz = b.column("f_servo[3]");
  for (const auto& row : b.rows) {
    CHECK(std::isfinite(row[fz]));
    CHECK(std::abs(row[u]) <= 0.2 * (1 + 1e-12));
  }
  // The chatter is detected and reported once, after the thermo block.
  CHECK(r.log.find("reverses at ±vel_max on every step") != std::string::npos);
}
