// Stability at the extremes (issue 9): very stiff and very soft materials, tiny and large
// particles, time steps up to twice the Rayleigh time, overlapping insertion, an overloaded and
// an over-tuned servo, one and zero particles. Each run ends normally or stops with a clear
// message; never a NaN in the output, never a crash.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Rayleigh time [s] of a sphere of radius r [m], density rho [kg/m^3], modulus y [Pa], ν 0.45.
double rayleigh(double r, double rho, double y) {
  const double nu = 0.45, g = y / (2 * (1 + nu));
  return M_PI * r * std::sqrt(rho / g) / (0.1631 * nu + 0.8766);
}

struct Bed {
  double radius = 0.002;    ///< [m]
  double young = 5e6;       ///< [Pa]
  double fraction = 0.1;    ///< dt as a fraction of the Rayleigh time
  double spacing = 2.1;     ///< lattice spacing in radii (< 2: created overlapping)
  double drop_speed = 0.0;  ///< initial downward speed [m/s]
  double sim_time = 0.0;    ///< simulated time [s]; 0: 3000 steps
  int per_side = 3;         ///< spheres per lattice side (per_side³ in all)
};

/// A lattice of equal spheres above a floor in a closed box, gravity on, hertz with history.
std::string bed_script(const Bed& b) {
  const double r = b.radius, a = b.spacing * r, half = 0.5 * b.per_side * a + 2 * r;
  const double dt = b.fraction * rayleigh(r, 2500, b.young);
  const long steps = b.sim_time > 0 ? std::lround(b.sim_time / dt) : 3000;
  std::string flags;
  if (b.young < 5e6) flags += " soft_particles yes";
  if (b.young > 1e9) flags += " hard_particles yes";
  std::string s = "units si\natom_style granular\natom_modify map array\nboundary f f f\n";
  s += "region box block " + num(-half) + " " + num(half) + " " + num(-half) + " " + num(half) +
       " 0 " + num(4 * half) + " units box\ncreate_box 1 box\n";
  for (int i = 0; i < b.per_side; ++i)
    for (int j = 0; j < b.per_side; ++j)
      for (int k = 0; k < b.per_side; ++k)
        s += "create_atoms 1 single " + num((i - 0.5 * (b.per_side - 1)) * a) + " " +
             num((j - 0.5 * (b.per_side - 1)) * a) + " " + num(r * 1.05 + k * a) + "\n";
  s += "set group all diameter " + num(2 * r) + " density 2500 vz " + num(-b.drop_speed) + "\n";
  s += "neighbor " + num(0.5 * r) + " bin\nneigh_modify delay 0\n";
  s += scenes::materials({.young = num(b.young), .restitution = "0.5"});
  s += scenes::hertz_history_pair(flags);
  s += "timestep " + num(dt) + "\nfix grav all gravity 9.81 vector 0.0 0.0 -1.0\n";
  s += "fix zw all wall/gran model hertz tangential history" + flags +
       " primitive type 1 zplane 0.0\n";
  // Side walls keep what flies apart in the box, so the bed's energy has to be dissipated.
  for (const char* axis : {"xplane", "yplane"})
    for (double at : {-half, half})
      s += "fix " + std::string(axis) + (at < 0 ? "lo" : "hi") +
           " all wall/gran model hertz tangential history" + flags + " primitive type 1 " + axis +
           " " + num(at) + "\n";
  s += "fix integr all nve/sphere\ncompute zmax all reduce max z\n";
  s += "thermo_style custom step atoms ke c_zmax\nthermo_modify format float %.10g\n";
  s += "thermo " + std::to_string(std::max(1L, steps / 20)) + "\nrun " + std::to_string(steps) +
       "\n";
  return s;
}

/// No thermo value is NaN or infinite.
void check_finite(const e2e::RunResult& r) {
  for (const auto& block : e2e::thermo_blocks(r.log))
    for (const auto& row : block.rows)
      for (double v : row) CHECK(std::isfinite(v));
  CHECK(r.log.find("nan") == std::string::npos);
  CHECK(r.log.find("inf ") == std::string::npos);
}

e2e::RunResult run_script(const e2e::TempDir& dir, const std::string& script) {
  dir.write("in.x", script);
  return e2e::run(dir, {"-in", "in.x"});
}

/// Ends normally, or stops as a runtime error (exit code 4) with a message; never a signal.
void check_clean_end(const e2e::RunResult& r, const std::string& what) {
  INFO(r.out, r.err);
  const auto blocks = e2e::thermo_blocks(r.log);
  double last_step = 0;
  for (const auto& block : blocks)
    for (const auto& row : block.rows)
      if (!row.empty()) last_step = row[0];
  MESSAGE(what, ": exit ", r.exit_code, ", last thermo step ", last_step,
          r.exit_code ? ", " + r.err.substr(0, r.err.find('\n')) : std::string());
  CHECK((r.exit_code == 0 || r.exit_code == 4));
  if (r.exit_code == 4) CHECK(r.err.find("error") != std::string::npos);
  check_finite(r);
}

/// 4×4×3 spheres (d 9 mm) settled on a floor for 2000 steps, then `servo` and its wall.
std::string servo_scene(const std::string& servo, int steps) {
  std::string s =
      "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
      "communicate single vel yes\nregion box block -0.02 0.02 -0.02 0.02 0 0.06 units box\n"
      "create_box 1 box\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k)
        s += "create_atoms 1 single " + num(-0.015 + i * 0.01) + " " + num(-0.015 + j * 0.01) +
             " " + num(0.0045 + k * 0.009) + "\n";
  s += scenes::servo_bed_settle();
  s += servo + "\n";
  s += scenes::servo_wall;
  s += "thermo_style custom step ke f_servo[3] f_servo[9]\nthermo_modify format float %.10g\n";
  s += "thermo 100\nrun " + std::to_string(steps) + "\n";
  return s;
}

}  // namespace

TEST_CASE("extremes: very stiff (E 1e11 Pa, matching dt) and very soft (E 1e5 Pa) beds") {
  for (double young : {1e11, 1e5}) {
    e2e::TempDir dir;
    Bed b;
    b.young = young;
    b.drop_speed = 0.5;
    b.sim_time = 0.01;
    const auto r = run_script(dir, bed_script(b));
    INFO("E = ", young, "\n", r.out, r.err);
    REQUIRE(r.exit_code == 0);
    check_finite(r);
    CHECK(r.out.find("Time step: dt =") != std::string::npos);
  }
}

TEST_CASE("extremes: tiny (10 µm) and large (0.1 m) particles in SI") {
  for (double radius : {1e-5, 0.1}) {
    e2e::TempDir dir;
    Bed b;
    b.radius = radius;
    b.drop_speed = 0.1;
    const auto r = run_script(dir, bed_script(b));
    INFO("r = ", radius, "\n", r.out, r.err);
    REQUIRE(r.exit_code == 0);
    check_finite(r);
  }
}

TEST_CASE("extremes: dt at 50 % and 100 % of the Rayleigh time end cleanly") {
  for (double fraction : {0.5, 1.0}) {
    e2e::TempDir dir;
    Bed b;
    b.fraction = fraction;
    b.drop_speed = 1.0;
    b.sim_time = 0.05;
    const auto r = run_script(dir, bed_script(b));
    INFO("fraction ", fraction, "\n", r.out, r.err);
    check_clean_end(r, "dt " + std::to_string(fraction) + " t_R");
    // Above 20 % of the Rayleigh time the run start warns.
    CHECK((r.out + r.err).find("of the Rayleigh time 0.0002519 s (more than 20 %)") !=
          std::string::npos);
  }
}

TEST_CASE("extremes: dt at 200 % of the Rayleigh time is stopped before anything is NaN") {
  e2e::TempDir dir;
  Bed b;
  b.fraction = 2.0;
  b.drop_speed = 1.0;
  b.sim_time = 0.05;
  const auto r = run_script(dir, bed_script(b));
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 4);
  check_finite(r);
  // The guard stops at the first contact beyond velocity Verlet's stability limit, names it
  // and quotes its figures and the time step, before anything is NaN.
  CHECK(r.err.find("error: the contact of particle") != std::string::npos);
  CHECK(r.err.find(" is unstable at step 1: ") != std::string::npos);
  CHECK(r.err.find("the time step 0.0005037 s is beyond velocity Verlet's stability limit") !=
        std::string::npos);
  CHECK(r.err.find("non-finite") == std::string::npos);
}

TEST_CASE("extremes: spheres created overlapping by half a radius fly apart without NaN") {
  e2e::TempDir dir;
  Bed b;
  b.spacing = 1.5;  // centre distance 1.5 r: every lattice neighbour overlaps by r/2
  b.sim_time = 0.02;
  b.fraction = 0.1;
  const auto r = run_script(dir, bed_script(b));
  INFO(r.out, r.err);
  check_clean_end(r, "created overlapping by r/2");
}

TEST_CASE("extremes: a servo target 1000x what the bed carries, and a servo with kp 1e6") {
  struct Case {
    const char* what;
    const char* servo;
  };
  const Case cases[] = {
      {"target x1000",
       "fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force "
       "axis 0 0 1 target_val -1500 vel_max 0.2 kp 0.3"},
      {"kp 1e6",
       "fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force "
       "axis 0 0 1 target_val -1.5 vel_max 0.2 kp 1e6"},
  };
  for (const Case& c : cases) {
    e2e::TempDir dir;
    dir.write("plate.stl", scenes::servo_bed_plate_stl);
    const auto r = run_script(dir, servo_scene(c.servo, 8000));
    INFO(c.what, "\n", r.out, r.err);
    check_clean_end(r, c.what);
  }
}

TEST_CASE("extremes: one particle and zero particles") {
  for (int per_side : {1, 0}) {
    e2e::TempDir dir;
    Bed b;
    b.per_side = per_side;
    b.drop_speed = 1.0;
    const auto r = run_script(dir, bed_script(b));
    INFO("particles ", per_side, "\n", r.out, r.err);
    REQUIRE(r.exit_code == 0);
    check_finite(r);
    const auto blocks = e2e::thermo_blocks(r.log);
    REQUIRE(blocks.size() == 1);
    CHECK(blocks[0].rows.back()[1] == per_side);
  }
}

TEST_CASE("extremes: two spheres created at the same centre stop with a clear message") {
  e2e::TempDir dir;
  Bed b;
  b.per_side = 1;
  std::string s = bed_script(b);
  const std::string one = "create_atoms 1 single ";
  const auto at = s.find(one);
  const auto eol = s.find('\n', at);
  s.insert(eol + 1, s.substr(at, eol - at + 1));  // the same create_atoms line twice
  const auto r = run_script(dir, s);
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 4);
  CHECK(r.err.find("error: particles 1 and 2 are at the same centre at step 0") !=
        std::string::npos);
  // Stopped before the step-0 thermo row, which would print -nan.
  check_finite(r);
}

// A sphere centred exactly on a mesh triangle has no direction to its closest point; the wall
// pushes it out along the face normal (it used to divide 0 by 0 and print -nan).
TEST_CASE("extremes: a sphere centred on a mesh face gives no NaN") {
  e2e::TempDir dir;
  dir.write("plate.stl", scenes::servo_bed_plate_stl);
  const std::string s =
      "units si\natom_style granular\natom_modify map array\nboundary f f f\n"
      "region box block -0.02 0.02 -0.02 0.02 0 0.06 units box\ncreate_box 1 box\n"
      "create_atoms 1 single 0.003 0.004 0.029\nset group all diameter 0.009 density 2500\n"
      "neighbor 0.002 bin\nneigh_modify delay 0\n" +
      scenes::contact_block() +
      "timestep 2.e-5\n"
      "fix integr all nve/sphere\n"
      "fix lid all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force "
      "axis 0 0 1 target_val -1.5 vel_max 0.2 kp 0.3\n"
      "fix lidwall all wall/gran model hertz tangential history mesh n_meshes 1 meshes lid\n"
      "thermo_style custom step ke f_lid[3]\nthermo 1\nrun 5\n";
  const auto r = run_script(dir, s);
  INFO(r.out, r.err);
  check_finite(r);
  if (r.exit_code != 0) CHECK(r.err.find("lid") != std::string::npos);
}

TEST_CASE("extremes: a velocity that overflows to infinity stops the run, whichever particle") {
  // Three spheres apart; one is pushed from 1.5e308 m/s past the largest double in the first
  // half kick. The boundary pass scans particles two at a time with one left over: the
  // particle is found in the pairs (1, 2) and alone (3).
  for (int bad = 1; bad <= 3; ++bad) {
    e2e::TempDir dir;
    const std::string script = R"(atom_style granular
atom_modify map array
boundary f f f
newton off
units si
region box block 0 1 0 1 0 1 units box
create_box 1 box
create_atoms 1 single 0.2 0.5 0.5 units box
create_atoms 1 single 0.5 0.5 0.5 units box
create_atoms 1 single 0.8 0.5 0.5 units box
set atom * diameter 0.01 density 1000
group bad id )" + std::to_string(bad) +
                               R"(
velocity bad set 1.5e308 0 0 units box
fix push bad addforce 2e307 0 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-2
fix integr all nve/sphere
run 5
)";
    const auto r = run_script(dir, script);
    INFO(bad, "\n", r.out, r.err);
    CHECK(r.exit_code == 4);
    CHECK(r.err.find("error: particle " + std::to_string(bad) +
                     " has a non-finite position or velocity at step 1") != std::string::npos);
  }
}
