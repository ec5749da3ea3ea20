// fix deform and change_box on orthogonal boxes: the box after N steps of each deform style
// against its closed form (LAMMPS' ramps), remap x as an affine map of the group, the every-N
// rule, change_box's operations in order, the located errors, and a deforming periodic bed
// continued exactly from a restart file written inside the run.
#include <doctest/doctest.h>
#include <cmath>

#include "scenes.h"

namespace {

// One particle in a 0.04 x 0.04 x 0.05 m box (periodic in x, y), no gravity, dt 1e-4 s.
std::string box_head(const std::string& boundary = "p p f") {
  return "units si\natom_style granular\natom_modify map array\nboundary " + boundary +
         "\nnewton off\ncommunicate single vel yes\n"
         "region domain block -0.02 0.02 -0.02 0.02 0.0 0.05 units box\ncreate_box 1 domain\n"
         "neighbor 0.001 bin\n" +
         scenes::materials() +
         "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep 1.e-4\n"
         "create_atoms 1 single 0.01 0.005 0.02\nset atom 1 diameter 0.004 density 2500\n"
         "fix integr all nve/sphere\n"
         "variable x1 equal x[1]\nvariable y1 equal y[1]\n"
         "thermo_style custom step lx ly lz vol xlo xhi ylo yhi v_x1 v_y1\n"
         "thermo_modify format float %.17g\n";
}

// The thermo row of `step` as numbers (step lx ly lz vol xlo xhi ylo yhi x1 y1).
std::vector<double> row_at(const std::string& log, long long step) {
  const auto rows = scenes::rows_by_step(log);
  auto it = rows.find(step);
  REQUIRE_MESSAGE(it != rows.end(), "no thermo row at step ", step, " in\n", log);
  std::istringstream in(it->second);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  REQUIRE(v.size() == 11);
  return v;
}

e2e::RunResult run_script(const e2e::TempDir& dir, const std::string& text) {
  dir.write("in.box", text);
  return e2e::run(dir, {"-in", "in.box"});
}

}  // namespace

TEST_CASE("fix deform: each style reaches its closed-form box after 2000 steps (T = 0.2 s)") {
  const double T = 0.2, L = 0.04, Lz = 0.05, V = L * L * Lz;
  struct Style {
    const char* spec;
    double lx, ly, lz;
  };
  const double lx_trate = L * std::exp(-0.3 * T);
  const double lx_wiggle = L + 0.004 * std::sin(2 * M_PI * T / 0.3);
  const double ly_var = L + 0.002 * std::sin(10 * T);
  const double l_two = std::sqrt(V / (1.2 * L) * L / Lz);  // y, z keep their ratio L : Lz
  const Style styles[] = {
      {"x final -0.01 0.03", L, L, Lz},
      {"x delta -0.002 0.004 y scale 0.8", L + 0.006, 0.8 * L, Lz},
      {"x vel -0.01 y erate -0.5", L - 0.01 * T, L * (1 - 0.5 * T), Lz},
      {"x trate -0.3 y volume", lx_trate, L * L / lx_trate, Lz},
      {"x wiggle 0.004 0.3 y variable v_dl v_rl z volume", lx_wiggle, ly_var,
       V / (lx_wiggle * ly_var)},
      {"x scale 1.2 y volume z volume", 1.2 * L, l_two, l_two * Lz / L},
  };
  for (const Style& s : styles) {
    CAPTURE(s.spec);
    e2e::TempDir dir;
    const auto r = run_script(dir, box_head() +
                                       "variable dl equal 0.002*sin(step*dt*10)\n"
                                       "variable rl equal 0.02*cos(step*dt*10)\n"
                                       "fix def all deform 1 " +
                                       std::string(s.spec) + "\nthermo 1000\nrun 2000\n");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const auto v = row_at(r.log, 2000);
    CHECK(v[1] == doctest::Approx(s.lx).epsilon(1e-12));
    CHECK(v[2] == doctest::Approx(s.ly).epsilon(1e-12));
    CHECK(v[3] == doctest::Approx(s.lz).epsilon(1e-12));
  }
}

TEST_CASE("fix deform: final ramps linearly, remap x maps the particle affinely, N steps apart") {
  e2e::TempDir dir;
  const auto r = run_script(dir, box_head() +
                                     "fix def all deform 10 x final -0.01 0.03 y final -0.01 "
                                     "0.01\nthermo 5\nrun 1000\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  // Halfway: x from -0.02..0.02 to -0.01..0.03 moved by 0.005; y shrank to 0.03 m.
  const auto mid = row_at(r.log, 500);
  CHECK(mid[5] == doctest::Approx(-0.015).epsilon(1e-12));
  CHECK(mid[6] == doctest::Approx(0.025).epsilon(1e-12));
  CHECK(mid[2] == doctest::Approx(0.03).epsilon(1e-12));
  // The particle keeps its fractional place: x 0.01 is 3/4 along x, y 0.005 is 5/8 along y.
  CHECK(mid[9] == doctest::Approx(-0.015 + 0.75 * 0.04).epsilon(1e-12));
  CHECK(mid[10] == doctest::Approx(-0.015 + 0.625 * 0.03).epsilon(1e-12));
  const auto end = row_at(r.log, 1000);
  CHECK(end[9] == doctest::Approx(0.02).epsilon(1e-12));
  // Every 10 steps only: step 5 still has the box of step 0, step 15 that of step 10.
  CHECK(row_at(r.log, 5)[5] == -0.02);
  CHECK(row_at(r.log, 15)[5] == row_at(r.log, 10)[5]);
  CHECK(row_at(r.log, 10)[5] > -0.02);
}

TEST_CASE("fix deform remap none leaves positions, and a second run ramps from its own start box") {
  e2e::TempDir dir;
  const auto r = run_script(dir, box_head() +
                                     "fix def all deform 1 x erate 0.5 remap none\nthermo 1000\n"
                                     "run 1000\nrun 1000\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto a = row_at(r.log, 1000), b = row_at(r.log, 2000);
  CHECK(a[1] == doctest::Approx(0.04 * 1.05).epsilon(1e-12));
  CHECK(b[1] == doctest::Approx(0.04 * 1.05 * 1.05).epsilon(1e-12));  // engineering, per run
  CHECK(b[9] == 0.01);
}

TEST_CASE("change_box: final, delta, scale with volume, set, remap and boundary, in order") {
  e2e::TempDir dir;
  const auto r = run_script(dir, box_head() +
                                     "change_box all x final -0.01 0.03 remap\n"
                                     "change_box all y delta -0.01 0.01\n"
                                     "change_box all x scale 2.0 z volume remap units box\n"
                                     "thermo 1\nrun 0\n"
                                     "change_box all boundary f f f\n"
                                     "run 0\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(r.out.find("Changing box ...") != std::string::npos);
  CHECK(r.log.find("  orthogonal box = (-0.01 -0.02 0) to (0.03 0.02 0.05)") != std::string::npos);
  const auto v = row_at(r.log, 0);
  CHECK(v[1] == doctest::Approx(0.08).epsilon(1e-12));  // x scaled by 2 about its middle 0.01
  CHECK(v[5] == doctest::Approx(-0.03).epsilon(1e-12));
  CHECK(v[2] == doctest::Approx(0.06).epsilon(1e-12));   // y grew by delta, not remapped
  CHECK(v[3] == doctest::Approx(0.025).epsilon(1e-12));  // z halved about 0.025: same volume
  CHECK(v[4] == doctest::Approx(0.04 * 0.06 * 0.05).epsilon(1e-12));
  // x: 0.01 → 0.02 (final, remapped) → 0.03 (scale, remapped); y stays 0.005.
  CHECK(v[9] == doctest::Approx(0.03).epsilon(1e-12));
  CHECK(v[10] == doctest::Approx(0.005).epsilon(1e-12));
  // The box print follows each size operation, as LIGGGHTS prints it (%g).
  CHECK(row_at(r.log, 0)[3] == doctest::Approx(0.025).epsilon(1e-12));
  CHECK(r.log.find("  orthogonal box = (-0.03 -0.03 0.0125) to (0.05 0.03 0.0375)") !=
        std::string::npos);
}

TEST_CASE("change_box remap wraps particles into a smaller periodic box") {
  e2e::TempDir dir;
  const auto r = run_script(dir, box_head() +
                                     "variable ix equal ix[1]\n"
                                     "thermo_style custom step lx v_x1 v_ix\n"
                                     "change_box all x final -0.02 0.0\nthermo 1\nrun 0\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto rows = scenes::rows_by_step(r.log);
  std::istringstream in(rows.at(0));
  double step, lx, x, ix;
  in >> step >> lx >> x >> ix;
  CHECK(lx == doctest::Approx(0.02));
  CHECK(x == doctest::Approx(-0.01).epsilon(1e-12));
  CHECK(ix == 1);
}

TEST_CASE("fix deform and change_box: located errors") {
  struct Bad {
    std::string line, message;
  };
  const Bad cases[] = {
      {"fix def all deform 1 xy erate 0.1", "fix deform tilt factors require triclinic box"},
      {"fix def all deform 0 x erate 0.1", "N must be a positive number of steps"},
      {"fix def all deform 1 x volume", "fix deform volume setting is invalid"},
      {"fix def all deform 1 z erate 0.1", "cannot use fix deform on a shrink-wrapped boundary"},
      {"fix def all deform 1 x erate 0.1 remap v", "remap v is not supported"},
      {"fix def all deform 1 x erate 0.1 units lattice", "servodem has no lattice"},
      {"fix def all deform 1 x erate -2000\nrun 10",
       "final box dimension due to fix deform is < 0.0"},
      {"fix def all deform 1 x erate 0.1\nfix def2 all deform 1 y erate 0.1\nrun 1",
       "more than one fix deform"},
      {"change_box all z volume", "change_box volume used incorrectly"},
      {"change_box all xy final 0.1", "cannot change box tilt factors for orthogonal box"},
      {"change_box nogroup x scale 2", "nogroup"},
      {"change_box all x scale -1", "not positive"},
  };
  for (const Bad& b : cases) {
    CAPTURE(b.line);
    e2e::TempDir dir;
    const auto r = run_script(dir, box_head("p p m") + b.line + "\n");
    CHECK(r.exit_code != 0);
    CHECK_MESSAGE(r.err.find(b.message) != std::string::npos, r.err);
    CHECK(r.err.find("in.box:") != std::string::npos);  // located at the script line
  }
}

TEST_CASE("fix deform: a periodic bed continued from a restart file inside the run is exact") {
  // 150 spheres poured into a periodic box are squeezed in x and y under gravity while they
  // settle: contacts across the periodic sides, rebuilds from the box-shortened skin and the
  // remap all matter. The ramp (box at the run start, its steps) is in the restart file.
  e2e::TempDir dir;
  const std::string physics =
      "neighbor 0.001 bin\nneigh_modify delay 0\n" + scenes::materials() +
      "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep 2.e-5\n"
      "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n"
      "fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0\n"
      "fix integr all nve/sphere\n"
      "fix def all deform 1 x erate -1.0 y trate -1.0 remap x\n"
      "thermo_style custom step atoms ke lx ly vol\nthermo_modify format float %.17g\n"
      "thermo 50\n";
  const std::string head =
      "units si\natom_style granular\natom_modify map array\nboundary p p f\nnewton off\n"
      "communicate single vel yes\n"
      "region domain block -0.015 0.015 -0.015 0.015 0.0 0.06 units box\n"
      "create_box 1 domain\n"
      "fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius "
      "constant 0.002\n"
      "fix pdd all particledistribution/discrete 32452843 1 pts 1.0\n"
      "region insreg block -0.015 0.015 -0.015 0.015 0.002 0.05 units box\n"
      "fix ins all insert/pack seed 32452867 distributiontemplate pdd maxattempt 200 "
      "insert_every once overlapcheck yes all_in yes vel constant 0. 0. -0.5 region insreg "
      "particles_in_region 150\n" +
      physics + "run 1\nunfix ins\n";
  dir.write("in.full", head + "restart 400 a.rst b.rst\nrun 1200\n");
  const auto full = e2e::run(dir, {"-in", "in.full", "-log", "log.full"});
  REQUIRE_MESSAGE(full.exit_code == 0, full.err);
  // `restart N` writes on multiples of N: 400 (a), 800 (b), 1200 (a).
  dir.write("in.cont",
            "units si\natom_style granular\natom_modify map array\nboundary p p f\n"
            "newton off\ncommunicate single vel yes\nread_restart b.rst\n" +
                physics + "run 401\n");
  const auto cont = e2e::run(dir, {"-in", "in.cont", "-log", "log.cont"});
  REQUIRE_MESSAGE(cont.exit_code == 0, cont.err);
  CHECK(dir.read("log.cont").find("WARNING") == std::string::npos);
  const auto ref = scenes::rows_by_step(dir.read("log.full"));
  const auto got = scenes::rows_by_step(dir.read("log.cont"));
  int compared = 0;
  for (const auto& row : got) {
    auto it = ref.find(row.first);
    REQUIRE_MESSAGE(it != ref.end(), "step ", row.first, " is not in the reference run");
    CHECK_MESSAGE(it->second == row.second, "step ", row.first, "\nreference: ", it->second,
                  "\ncontinued: ", row.second);
    ++compared;
  }
  CHECK(compared == 10);  // steps 800 .. 1200 every 50, then 1201
  // The box did shrink (so the test can fail): 1200 steps at -1 1/s over 0.024 s.
  std::istringstream last(ref.at(1200));
  double step, atoms, ke, lx;
  last >> step >> atoms >> ke >> lx;
  CHECK(lx < 0.03 * 0.99);
}
