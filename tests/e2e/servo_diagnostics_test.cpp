// The servo's and the meshes' warnings and notes (issues 16, 20, 21), each pinned by its text:
// what happened, where (file:line:col and a caret), and what to change. Warnings go to the
// screen and the log; set-up errors exit 3 before step 1.
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// Three spheres resting on the floor of a fixed box (d 9 mm); each case adds its mesh lines.
std::string three_spheres() {
  return R"X(units si
atom_style granular
boundary f f f
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
create_atoms 1 single 0 0 0.005
create_atoms 1 single 0.01 0 0.005
create_atoms 1 single 0 0.01 0.005
set group all diameter 0.009 density 2500
neighbor 0.002 bin
neigh_modify delay 0
)X" + scenes::contact_block() +
         R"X(timestep 2.e-5
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
)X";
}

// Runs `script` (as in.s, with the servo bed's plate as plate.stl) with the log on.
e2e::RunResult run_scene(const e2e::TempDir& dir, const std::string& script) {
  dir.write("plate.stl", scenes::servo_bed_plate_stl);
  dir.write("in.s", script);
  return e2e::run(dir, {"-in", "in.s", "-screen", "none"});
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("servo without target_val: accepted with a located warning, and the wall measures") {
  // LIGGGHTS 3.8 prints, for this scene, f_servo[3] = 3.85918527806 at step 100 and
  // 3.31091215176 at step 500, with the centre fixed at z = 0.0085 m.
  e2e::TempDir dir;
  const auto r = run_scene(
      dir, three_spheres() +
               "fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0 0 -0.0205 "
               "com 0 0 0.0085 ctrlPV force axis 0 0 1 vel_max 0.5\n" +
               scenes::servo_wall +
               "thermo_style custom step f_servo[3] f_servo[9] f_servo[13]\n"
               "thermo_modify format float %20.12g\n"
               "thermo 100\n"
               "run 500\n");
  REQUIRE(r.exit_code == 0);
  CHECK(has(r.log,
            R"X(WARNING: in.s:22:15: fix servo mesh/surface/stress/servo has no 'target_val': this wall never moves (as in LIGGGHTS 3.8); f_servo[1..6] still report the force and torque on it. Add 'target_val V' (or 'fix_modify servo target_val V') to servo it
fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0 0 -0.0205 com 0 0 0.0085 ctrlPV force axis 0 0 1 vel_max 0.5
              ^~~~~~~~~~~~~~~~~~~~~~~~~
)X"));
  const auto b = scenes::single_block(r);
  const auto fz = scenes::column(b, "f_servo[3]");
  const auto z = scenes::column(b, "f_servo[9]");
  const auto v = scenes::column(b, "f_servo[13]");
  REQUIRE(fz.size() == 6);
  CHECK(fz[1] == doctest::Approx(3.85918527806).epsilon(1e-9));
  CHECK(fz[5] == doctest::Approx(3.31091215176).epsilon(1e-9));
  for (double zz : z) CHECK(zz == 0.0085);
  CHECK(scenes::max_abs(v) == 0.0);
}

TEST_CASE("servodem extensions: 'mode adaptive' gets one located note at its first use") {
  e2e::TempDir dir;
  const std::string servo =
      "fix NAME all mesh/surface/stress/servo file plate.stl type 1 move 0 0 -0.0205 com 0 0 "
      "0.0085 ctrlPV force axis 0 0 1 target_val -2 vel_max 0.05 mode adaptive\n";
  std::string two = servo;
  two.replace(two.find("NAME"), 4, "servo");
  std::string again = servo;
  again.replace(again.find("NAME"), 4, "other");
  const auto r = run_scene(dir, three_spheres() + two + again);
  REQUIRE(r.exit_code == 0);
  const std::string note =
      "in.s:22:146: note: servodem extension: LIGGGHTS 3.8 rejects this (mode adaptive)\n";
  CHECK(has(r.log, note));
  CHECK(r.log.find(note) == r.log.rfind(note));  // once per kind
  CHECK_FALSE(has(r.log, "in.s:23:146: note"));
  CHECK_FALSE(has(r.log, "WARNING"));
}
