// fix move/mesh through the real binary: a floor moved by `linear` drags a particle exactly as
// a `shear`-moving primitive plane does; two movers on one mesh add up; a floor lifted by
// `linear` carries a particle up through several skins; a floor turned by `rotate` acts like a
// static mesh with the same `surface_ang_vel`. Particles overlap freely (`pair_style none`),
// each seeing only its own wall through the mesh fix groups.
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

using scenes::num;

std::string header(double box) {
  return R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
region box block )" +
         num(-box) + " " + num(box) + " " + num(-box) + " " + num(box) + R"( -0.01 0.05 units box
create_box 1 box
)";
}

std::string floor_stl() {
  scenes::Grid g;
  g.nx = g.ny = 8;
  g.x0 = g.y0 = -0.04;
  g.x1 = g.y1 = 0.04;
  return scenes::stl(g.triangles());
}

std::string columns_for(int n, std::string& vars) {
  std::string cols;
  for (int k = 1; k <= n; ++k)
    for (const char* f :
         {"x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "omegax", "omegay", "omegaz"}) {
      const std::string name = std::string(f) + std::to_string(k);
      vars += "variable " + name + " equal " + f + "[" + std::to_string(k) + "]\n";
      cols += " v_" + name;
    }
  return cols;
}

double worst_relative(const e2e::ThermoBlock& b, int i, int j, const char* field) {
  const auto a = scenes::column(b, std::string("v_") + field + std::to_string(i));
  const auto t = scenes::column(b, std::string("v_") + field + std::to_string(j));
  return scenes::max_diff(a, t) / std::max(scenes::max_abs(t), 1e-300);
}

}  // namespace

TEST_CASE("move/mesh linear, superposed movers, lift and rotate move particles as they should") {
  const double r = 0.002, v = 0.2, lift = 0.1, omega = M_PI;
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl());
  std::string s = header(0.05);
  // 1 on the moving floor, 2 on the shear plane, 3 on the floor moved by two movers,
  // 4 on the lifted floor, 5 on the turning floor, 6 on the static turntable mesh.
  const double x0[6] = {0.0, 0.0, 0.0, 0.0, 0.02, 0.02};
  for (int k = 0; k < 6; ++k)
    s += "create_atoms 1 single " + num(x0[k]) + " 0.001 " + num(r) + "\n";
  s += "set type 1 diameter " + num(2 * r) + " density 2500\n";
  for (int k = 1; k <= 6; ++k)
    s += "group g" + std::to_string(k) + " id " + std::to_string(k) + "\n";
  s += scenes::materials(1, "0.5");
  s += "pair_style none\ntimestep 1e-5\nneighbor 0.001 bin\nneigh_modify delay 0\n";
  s += "fix grav all gravity 9.81 vector 0 0 -1\n";
  s += "fix slide g1 mesh/surface/stress file floor.stl type 1\n";
  s += "fix twice g3 mesh/surface/stress file floor.stl type 1\n";
  s += "fix lifter g4 mesh/surface/stress file floor.stl type 1\n";
  s += "fix turn g5 mesh/surface/stress file floor.stl type 1\n";
  s += "fix table g6 mesh/surface/stress file floor.stl type 1 surface_ang_vel origin 0 0 0 axis 0 "
       "0 1 omega " +
       num(omega) + "\n";
  s += "fix walls all wall/gran model hertz tangential history mesh n_meshes 5 meshes slide twice "
       "lifter turn table\n";
  s +=
      "fix shear g2 wall/gran model hertz tangential history primitive type 1 zplane 0.0 shear x " +
      num(v) + "\n";
  s += "fix mv1 all move/mesh mesh slide linear " + num(v) + " 0 0\n";
  s += "fix mv2 all move/mesh mesh twice linear " + num(0.5 * v) + " 0 0\n";
  s += "fix mv3 all move/mesh mesh twice linear " + num(0.5 * v) + " 0 0\n";
  s += "fix mv4 all move/mesh mesh lifter linear 0 0 " + num(lift) + "\n";
  s += "fix mv5 all move/mesh mesh turn rotate origin 0 0 0 axis 0 0 1 period " +
       num(2 * M_PI / omega) + "\n";
  s += "fix integ all nve/sphere\n";
  std::string vars;
  const std::string cols = columns_for(6, vars);
  s += vars + "thermo_style custom step time" + cols + " f_slide[1] f_lifter[3]\n";
  s += "thermo_modify format float %.17g\nthermo 50\nrun 6000\n";
  dir.write("in.move", s);
  const auto res = e2e::run(dir, {"-in", "in.move"});
  REQUIRE_MESSAGE(res.exit_code == 0, res.err);
  const auto b = scenes::single_block(res);
  REQUIRE(b.rows.size() == 121);
  double worst_shear = 0, worst_twice = 0, worst_turn = 0;
  for (const char* f :
       {"x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "omegax", "omegay", "omegaz"}) {
    CAPTURE(f);
    if (std::string(f) != "y" && std::string(f) != "vy" && std::string(f) != "omegax" &&
        std::string(f) != "fy" && std::string(f) != "omegaz") {
      worst_shear = std::max(worst_shear, worst_relative(b, 1, 2, f));
      CHECK(worst_relative(b, 1, 2, f) <= 1e-12);
    }
    worst_twice = std::max(worst_twice, worst_relative(b, 3, 1, f));
    CHECK(worst_relative(b, 3, 1, f) <= 1e-12);
    worst_turn = std::max(worst_turn, worst_relative(b, 5, 6, f));
    CHECK(worst_relative(b, 5, 6, f) <= 1e-10);
  }
  const auto last = [&](const std::string& c) {
    return b.rows.back()[static_cast<std::size_t>(b.column(c))];
  };
  // the floor dragged the particle forward: it slid, then rolls without slip at 2/7 of the
  // floor speed (angular momentum about the contact point is conserved)
  CHECK(last("v_vx1") == doctest::Approx(2.0 / 7.0 * v).epsilon(0.02));
  CHECK(last("f_slide[1]") != 0.0);
  // the lifted floor carried particle 4 up by lift·t (5 skins), in contact all along
  REQUIRE(b.column("Time") >= 0);
  const double t = last("Time");
  const double gap = last("v_z4") - lift * t;
  CHECK(gap < r);
  CHECK(gap > r - 5e-5);
  CHECK(last("f_lifter[3]") < 0.0);
  // the turntable spun particle 5 up about the z axis
  CHECK(last("v_vy5") > 0.0);
  MESSAGE("move/mesh: worst relative difference linear vs shear "
          << worst_shear << ", two movers vs one " << worst_twice << ", rotate vs surface_ang_vel "
          << worst_turn << "; lift gap " << gap << " m");
}

TEST_CASE("mesh/surface scale, move and rotate apply in the order written") {
  const double r = 0.002;
  // A unit square in the plane y = 0 (x, z in [0, 1] x [-0.5, 0.5]): after 'rotate axis 1 0 0
  // angle 90' it lies in z = 0 with y in [-0.5, 0.5].
  std::vector<scenes::Tri> sq{{{{0, 0, -0.5}, {1, 0, -0.5}, {1, 0, 0.5}}},
                              {{{0, 0, -0.5}, {1, 0, 0.5}, {0, 0, 0.5}}}};
  e2e::TempDir dir;
  dir.write("square.stl", scenes::stl(sq));
  std::string s = header(0.05);
  // 1: rotate, scale 0.02, move up 0.01 → plane z = 0.01 over x in [0, 0.02], y in [-0.01, 0.01]
  // 2: rotate, move up 0.5, scale 0.02 → plane z = 0.01 as well (the move is scaled)
  // 3: rotate, move up 0.01, scale 0.02 → plane z = 0.0002
  const double planes[3] = {0.01, 0.01, 0.0002};
  for (int k = 0; k < 3; ++k)
    s += "create_atoms 1 single 0.01 0.0 " + num(planes[k] + r + 0.0003) + "\n";
  s += "set type 1 diameter " + num(2 * r) + " density 2500\n";
  for (int k = 1; k <= 3; ++k)
    s += "group g" + std::to_string(k) + " id " + std::to_string(k) + "\n";
  s += scenes::materials(1, "0.5");
  s += R"(pair_style none
timestep 1e-5
neighbor 0.001 bin
neigh_modify delay 0
fix grav all gravity 9.81 vector 0 0 -1
fix a g1 mesh/surface/stress file square.stl type 1 rotate axis 1 0 0 angle 90 scale 0.02 move 0 0 0.01
fix b g2 mesh/surface/stress file square.stl type 1 rotate axis 1 0 0 angle 90 move 0 0 0.5 scale 0.02
fix c g3 mesh/surface/stress file square.stl type 1 rotate axis 1 0 0 angle 90 move 0 0 0.01 scale 0.02
fix walls all wall/gran model hertz tangential history mesh n_meshes 3 meshes a b c
fix integ all nve/sphere
variable z1 equal z[1]
variable z2 equal z[2]
variable z3 equal z[3]
thermo_style custom step v_z1 v_z2 v_z3 f_a[3] f_b[3] f_c[3]
thermo_modify format float %.17g
thermo 1000
run 10000
)";
  dir.write("in.place", s);
  const auto res = e2e::run(dir, {"-in", "in.place"});
  REQUIRE_MESSAGE(res.exit_code == 0, res.err);
  const auto b = scenes::single_block(res);
  REQUIRE(!b.rows.empty());
  const auto last = [&](const std::string& c) {
    return b.rows.back()[static_cast<std::size_t>(b.column(c))];
  };
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  for (int k = 1; k <= 3; ++k) {
    CAPTURE(k);
    const double gap = last("v_z" + std::to_string(k)) - planes[k - 1];
    CHECK(gap < r);
    CHECK(gap > r - 5e-5);
  }
  for (const char* f : {"f_a[3]", "f_b[3]", "f_c[3]"})
    CHECK(last(f) == doctest::Approx(-m * 9.81).epsilon(1e-6));
}

TEST_CASE("move/mesh errors name the word or the fix") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl());
  const std::string base = header(0.05) + scenes::materials(1, "0.5") +
                           "fix floor all mesh/surface file floor.stl type 1\n"
                           "fix belt all mesh/surface file floor.stl type 1 surface_vel 1 0 0\n";
  struct Case {
    std::string line, message;
  };
  const std::vector<Case> cases{
      {"fix mv all move/mesh mesh nope linear 1 0 0",
       "could not find the mesh fix ID 'nope' (mesh fixes: floor, belt)"},
      {"fix mv all move/mesh mesh flor linear 1 0 0",
       "could not find the mesh fix ID 'flor', did you mean 'floor'? (mesh fixes: floor, belt)"},
      {"fix mv all move/mesh floor linear 1 0 0", "expected keyword 'mesh'"},
      {"fix mv all move/mesh mesh floor rotate origin 0 0 0 period 1", "expected keyword 'axis'"},
      {"fix mv all move/mesh mesh floor rotate axis 0 0 1 period 1", "expected keyword 'origin'"},
      {"fix mv all move/mesh mesh floor wiggle amplitude 0 0 0.01 period 0",
       "the period must be > 0"},
      {"fix mv all move/mesh mesh floor riggle origin 0 0 0 axis 0 0 0 period 1 amplitude 5",
       "the rotation axis has zero length"},
      {"fix mv all move/mesh mesh floor spin 1", "a mesh movement type"},
      {"fix mv all move/mesh mesh floor viblin axis 0 0 1", "not supported by servodem"},
      {"fix mv all move/mesh mesh belt linear 1 0 0", "surface_vel"},
      {"fix mv all move/mesh mesh floor linear 1 0 0 extra", "unexpected 'extra'"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.line);
    dir.write("in.bad", base + c.line + "\n");
    const auto r = e2e::run(dir, {"-in", "in.bad"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(r.err.find("in.bad:") != std::string::npos);
  }
}

TEST_CASE("move/mesh cannot be combined with a servo wall on the same mesh") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl());
  const std::string s =
      header(0.05) + scenes::materials(1, "0.5") + R"(create_atoms 1 single 0 0 0.01
set atom 1 diameter 0.004 density 2500
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix servo all mesh/surface/stress/servo file floor.stl type 1 com 0 0 0 ctrlPV force axis 0 0 1 target_val -1 vel_max 0.01 kp 1
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo
fix mv all move/mesh mesh servo linear 0 0 0.1
run 1
)";
  dir.write("in.servo", s);
  const auto r = e2e::run(dir, {"-in", "in.servo"});
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("superposition") != std::string::npos);
}
