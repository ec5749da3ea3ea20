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
  CHECK(has(
      r.log,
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

namespace {

// The servo bed's plate written in another length unit: `unit` = "mm" or "cm".
std::string plate_in(const std::string& unit) {
  std::string stl = scenes::servo_bed_plate_stl;
  const std::string side = unit == "mm" ? "19" : "1.9", height = unit == "mm" ? "29" : "2.9";
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"0.019", side},
                                 std::pair<std::string, std::string>{"0.029", height}})
    for (auto at = stl.find(from); at != std::string::npos; at = stl.find(from, at + to.size()))
      stl.replace(at, from.size(), to);
  return stl;
}

struct PlacementCase {
  const char* what;
  const char* tail;     ///< lines after three_spheres()
  const char* message;  ///< standard error, exactly (exit 3, before step 1)
};

const PlacementCase placement_cases[] = {
    {"a servo mesh in mm",
     R"X(fix servo all mesh/surface/stress/servo file plate_mm.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -2 vel_max 0.5
fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo
run 10
)X",
     R"X(in.s:22:46: error: fix servo mesh/surface/stress/servo: the mesh in 'plate_mm.stl' spans 38 m, 633 times the box's largest side (0.06 m): is the file in mm or cm? add 'scale 0.001' to the fix line
fix servo all mesh/surface/stress/servo file plate_mm.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -2 vel_max 0.5
                                             ^~~~~~~~~~~~
)X"},
    {"a plain mesh in cm",
     R"X(fix floor all mesh/surface file plate_cm.stl type 1
fix fw all wall/gran model hertz tangential history mesh n_meshes 1 meshes floor
run 10
)X",
     R"X(in.s:22:33: error: fix floor mesh/surface: the mesh in 'plate_cm.stl' spans 3.8 m, 63.3 times the box's largest side (0.06 m): is the file in mm or cm? add 'scale 0.01' to the fix line
fix floor all mesh/surface file plate_cm.stl type 1
                                ^~~~~~~~~~~~
)X"},
    {"a mesh entirely outside the box",
     R"X(fix floor all mesh/surface file plate.stl type 1 move 0.05 0 0
fix fw all wall/gran model hertz tangential history mesh n_meshes 1 meshes floor
run 10
)X",
     R"X(in.s:22:33: error: fix floor mesh/surface: the mesh in 'plate.stl' lies entirely outside the box: its x range 0.031..0.069 m does not meet the box's -0.02..0.02 m, so no particle can touch it; place it with 'move dx dy dz' (or check the file's units)
fix floor all mesh/surface file plate.stl type 1 move 0.05 0 0
                                ^~~~~~~~~
)X"},
    {"a servo mesh that starts beyond a fixed boundary",
     R"X(fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0.015 0 -0.0205 com 0.015 0 0.0085 ctrlPV force axis 0 0 1 target_val -2 vel_max 0.5
fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo
run 10
)X",
     R"X(in.s:22:46: error: fix servo mesh/surface/stress/servo: triangle 1 of 'plate.stl' starts outside the box, beyond the fixed boundary xhi = 0.02 m (its centroid is at (0.0213333333, -0.00633333333, 0.0085) m); a moving mesh must start inside: place it with 'move dx dy dz' or widen the box
fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0.015 0 -0.0205 com 0.015 0 0.0085 ctrlPV force axis 0 0 1 target_val -2 vel_max 0.5
                                             ^~~~~~~~~
)X"},
};

}  // namespace

TEST_CASE(
    "mesh placement: a mesh in mm or cm, outside the box or starting outside stops at set-up") {
  for (const PlacementCase& c : placement_cases) {
    CAPTURE(c.what);
    e2e::TempDir dir;
    dir.write("plate_mm.stl", plate_in("mm"));
    dir.write("plate_cm.stl", plate_in("cm"));
    const auto r = run_scene(dir, three_spheres() + c.tail);
    CHECK(r.exit_code == 3);
    CHECK(r.err == c.message);
    CHECK_FALSE(has(r.log, "Step"));  // before step 1: no thermo block
  }
}

TEST_CASE("servo: a com far from its mesh gets a located warning that com does not move it") {
  e2e::TempDir dir;
  const auto r = run_scene(
      dir, three_spheres() +
               "fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.5 ctrlPV "
               "force axis 0 0 1 target_val -2 vel_max 0.5\n" +
               scenes::servo_wall + "run 10\n");
  CHECK(r.exit_code == 0);
  CHECK(has(
      r.log,
      R"X(WARNING: in.s:22:63: fix servo: com (0, 0, 0.5) is 0.471 m from the mesh, farther than the mesh's size (0.05374 m). com is the wall's reference point (the torque is taken about it, f_servo[7..9] report it, torque mode turns about it); it does not move the mesh: place the mesh with 'move dx dy dz' and give com inside it
fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.5 ctrlPV force axis 0 0 1 target_val -2 vel_max 0.5
                                                              ^~~
)X"));
}

TEST_CASE("servo: a run whose wall touched no particle ends with a warning that says why") {
  e2e::TempDir dir;
  const auto r = run_scene(
      dir, three_spheres() +
               "fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 "
               "ctrlPV force axis 0 0 1 target_val -2 vel_max 1e-9\n" +
               scenes::servo_wall + "thermo 500\nrun 1000\n");
  REQUIRE(r.exit_code == 0);
  const std::string warning =
      R"X(WARNING: in.s:22:1: fix servo: the servo wall touched no particle in this run, so it never reached target_val -2: it moved -2.01e-13 m along the axis (vel_max 1e-09 m/s allows at most 2e-11 m in 1000 steps); without contact the PID drives it at kp*vel_max = 1e-11 m/s plus the ki term. Raise vel_max, place the wall nearer the particles ('move dx dy dz' on the fix line), or check the target's sign (a negative target moves the wall along -axis)
fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -2 vel_max 1e-9
^~~
)X";
  CHECK(has(r.log, warning));
  // After the run summary, never inside the thermo block.
  CHECK(r.log.find(warning) > r.log.find("Loop time of"));

  // A wall that reaches the bed says nothing.
  e2e::TempDir near;
  const auto ok = run_scene(
      near, three_spheres() +
                "fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 "
                "ctrlPV force axis 0 0 1 target_val -2 vel_max 0.5 kp 1\n" +
                scenes::servo_wall + "thermo 500\nrun 3000\n");  // contact after ~2000 steps
  REQUIRE(ok.exit_code == 0);
  CHECK_FALSE(has(ok.log, "touched no particle"));
}

namespace {

// The plate pressed on the three spheres from the start (K and γ measured at set-up), P mode
// with gain `kp` towards 5 N, 2000 steps.
e2e::RunResult pressed_plate(const e2e::TempDir& dir, const std::string& kp) {
  return run_scene(
      dir, three_spheres() +
               "fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0 0 -0.0205 "
               "com 0 0 0.0085 ctrlPV force axis 0 0 1 target_val -5 vel_max 0.5 kp " +
               kp + "\n" + scenes::servo_wall +
               "thermo_style custom step f_servo[3] f_servo[13]\nthermo 10\nrun 2000\n");
}

}  // namespace

TEST_CASE(
    "servo loop rule: kp*vel_max*(K*dt + 2*gamma)/|target| < 2, printed with the kp that fits") {
  // kp 3: a = 0.16 alone (the old rule kp*vel_max*K*dt/|target| < 1 called this stable), but the
  // damping term makes the index 3.44: the warning fires and the wall chatters.
  e2e::TempDir high;
  const auto r = pressed_plate(high, "3");
  REQUIRE(r.exit_code == 0);
  CHECK(has(
      r.log,
      R"X(WARNING: in.s:22:1: fix servo: expect chatter at ±vel_max (the loop is unstable): the P loop on this bed settles only while kp*vel_max*(K*dt + 2*gamma)/|target| < 2; here kp 3, vel_max 0.5 m/s, K ~ 2.66e+04 N/m, gamma ~ 5.46 kg/s (3 wall contacts), dt 2e-05 s, |target| 5 give 0.16 + 2*1.64 = 3.44; kp 0.873 makes it 1
fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0 0 -0.0205 com 0 0 0.0085 ctrlPV force axis 0 0 1 target_val -5 vel_max 0.5 kp 3
^~~
)X"));
  CHECK(has(r.log,
            "WARNING: in.s:22:1: fix servo: the servo wall reverses at ±vel_max on every "
            "step since step 103 (chatter): the force alternates and never settles. Gains "
            "kp 3 ki 0 kd 0: the P loop on this bed settles only while "
            "kp*vel_max*(K*dt + 2*gamma)/|target| < 2; here kp 3"));
  const auto u = scenes::column(scenes::single_block(r), "f_servo[13]");
  REQUIRE(u.size() > 150);
  for (std::size_t k = 150; k < u.size(); ++k) CHECK(std::abs(u[k]) == doctest::Approx(0.5));

  // kp 0.3: index 0.34, no warning, and the force settles on the target.
  e2e::TempDir low;
  const auto ok = pressed_plate(low, "0.3");
  REQUIRE(ok.exit_code == 0);
  CHECK_FALSE(has(ok.log, "WARNING"));
  const auto f = scenes::column(scenes::single_block(ok), "f_servo[3]");
  REQUIRE_FALSE(f.empty());
  CHECK(f.back() == doctest::Approx(5.0).epsilon(1e-4));
}

TEST_CASE("servo after read_restart: another com or move, and a fix_modify that resets I, say so") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) {
    MESSAGE("shared/ not found: restart scene test skipped");
    return;
  }
  const std::string physics = scenes::physics("ki 1");
  dir.write("in.first", scenes::head(physics) + "run 300\nwrite_restart st.rst\n");
  REQUIRE(e2e::run(dir, {"-in", "in.first", "-log", "none", "-screen", "none"}).exit_code == 0);

  // The redefinition moves the plate and its com: the file's state wins, and a warning says so.
  std::string moved = physics;
  moved.replace(moved.find("com 0. 0. 0.0335"), 16, "com 0. 0. 0.04");
  moved.replace(moved.find("move 0. 0. -0.0065"), 18, "move 0. 0. -0.006");
  dir.write("in.moved", scenes::tail("st.rst", moved) + "run 10\n");
  const auto r = e2e::run(dir, {"-in", "in.moved", "-screen", "none"});
  REQUIRE(r.exit_code == 0);
  CHECK(has(
      r.log,
      R"X(WARNING: in.moved:19:81: fix servo: this line's com (0, 0, 0.04; the file's run began at (0, 0, 0.0335)) and mesh placement (the file or its scale/move/rotate) differ from the state the restart file holds; the file's state replaces them: the wall continues at centre (0, 0, 0.0325974) with its nodes from the file. To start a wall at the new place, give the fix another ID
fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0. 0. -0.006 com 0. 0. 0.04 ctrlPV force axis 0. 0. 1. target_val -20 vel_max 0.5 kp 0.3 ki 1
                                                                                ^~~
)X"));

  // fix_modify ctrlParam (twice) resets the restored integral: one warning, at the first.
  dir.write("in.modify", scenes::tail("st.rst", physics) +
                             "fix_modify servo ctrlParam 0.3 1 0\n"
                             "fix_modify servo target_val -20\nrun 10\n");
  const auto m = e2e::run(dir, {"-in", "in.modify", "-screen", "none"});
  REQUIRE(m.exit_code == 0);
  const std::string reset =
      R"X(WARNING: in.modify:24:18: fix servo: fix_modify ctrlParam resets the integral I = 0.119549 N s that restart file 'st.rst', section 9 (fix servo mesh/surface/stress/servo) restored (as LIGGGHTS does), so this run departs from the uninterrupted one. To continue exactly, write the gains (kp ki kd) on the fix line after read_restart instead
fix_modify servo ctrlParam 0.3 1 0
                 ^~~~~~~~~
)X";
  CHECK(has(m.log, reset));
  CHECK(m.log.find("resets the integral") == m.log.rfind("resets the integral"));
  CHECK_FALSE(has(m.log, "this line's com"));
}

TEST_CASE("dump mesh/vtk stress on a mesh without stress warns once that it writes zeros") {
  e2e::TempDir dir;
  const auto r = run_scene(
      dir, three_spheres() +
               "fix floor all mesh/surface file plate.stl type 1 move 0 0 -0.0205\n"
               "fix fw all wall/gran model hertz tangential history mesh n_meshes 1 meshes floor\n"
               "dump d all mesh/vtk 50 mesh_*.vtk stress floor\n"
               "run 100\nrun 100\n");
  REQUIRE(r.exit_code == 0);
  const std::string warning =
      "WARNING: dump d mesh/vtk: 'stress' writes the wall stress, but fix floor (mesh/surface) "
      "keeps no wall forces, so its pressure and shear stress are written as 0; define it as "
      "mesh/surface/stress (or with 'stress on') to get them\n";
  CHECK(has(r.log, warning));
  CHECK(r.log.find(warning) == r.log.rfind(warning));       // once, not at every run
  CHECK(r.log.find(warning) > r.log.find("Loop time of"));  // after the first thermo block
}

TEST_CASE("f_servo columns: out of range points at the word, 13..16 note once that they are ours") {
  e2e::TempDir dir;
  const std::string servo =
      "fix servo all mesh/surface/stress/servo file plate.stl type 1 move 0 0 -0.0205 "
      "com 0 0 0.0085 ctrlPV force axis 0 0 1 target_val -1 vel_max 0.1\n";
  // f_servo[30]: the caret under the keyword, not under thermo_style.
  auto r = run_scene(dir, three_spheres() + servo + scenes::servo_wall +
                              "thermo_style custom step f_servo[3] f_servo[30]\nrun 10\n");
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("in.s:24:37: error: thermo fix vector 'f_servo[30]' is accessed out of range "
                   "([30] of 16)\n"
                   "thermo_style custom step f_servo[3] f_servo[30]\n"
                   "                                    ^~~~~~~~~~~\n") == 0);
  // f_servo[13] and [14]: LIGGGHTS 3.8 has 12 columns; one note at the first, in the log.
  r = run_scene(dir, three_spheres() + servo + scenes::servo_wall +
                         "thermo_style custom step f_servo[9] f_servo[13] f_servo[14]\nrun 10\n"
                         "run 10\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::string note = "note: servodem extension: LIGGGHTS 3.8 rejects this";
  const auto at = r.log.find(note);
  REQUIRE(at != std::string::npos);
  CHECK(r.log.rfind("in.s:24:37: ", at) != std::string::npos);
  CHECK(r.log.find(note, at + 1) == std::string::npos);  // once, not per column or per run
}
