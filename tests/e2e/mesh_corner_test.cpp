// A particle pressed into a concave corner feels both walls: once for a floor mesh and a side
// mesh, once for one folded mesh holding both faces, and once for two primitive planes. With
// gravity pointing into the corner at 45°, each wall carries m·g/√2 when settled, and the three
// particles (overlapping freely under `pair_style none`) follow the same path.
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

using scenes::num;
using scenes::P;
using scenes::Tri;

std::vector<Tri> floor_tris() {
  scenes::Grid g;
  g.nx = g.ny = 4;
  g.x0 = 0;
  g.x1 = 0.02;
  g.y0 = -0.01;
  g.y1 = 0.01;
  return g.triangles();
}

// The plane x = 0 for y in [-0.01, 0.01], z in [0, 0.02]: the floor grid turned up.
std::vector<Tri> side_tris() {
  std::vector<Tri> out;
  for (Tri t : floor_tris()) {
    for (P& p : t) p = P{0.0, p.y, p.x};
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST_CASE("a particle in a concave corner feels both walls, for two meshes and for a folded mesh") {
  const double r = 0.002;
  e2e::TempDir dir;
  dir.write("floor.stl", scenes::stl(floor_tris()));
  dir.write("side.stl", scenes::stl(side_tris()));
  std::vector<Tri> folded = floor_tris();
  for (const Tri& t : side_tris()) folded.push_back(t);
  dir.write("folded.stl", scenes::stl(folded));
  std::string s = R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
region box block -0.01 0.03 -0.02 0.02 -0.01 0.03 units box
create_box 1 box
)";
  for (int k = 0; k < 3; ++k) s += "create_atoms 1 single " + num(r) + " 0.001 " + num(r) + "\n";
  s += "set type 1 diameter " + num(2 * r) + " density 2500\n";
  s += "group two id 1\ngroup fold id 2\ngroup prim id 3\n";
  s += scenes::materials(1, "0.5");
  s += R"(pair_style none
timestep 1e-5
neighbor 0.001 bin
neigh_modify delay 0
fix grav all gravity 9.81 vector -1 0 -1
fix floor two mesh/surface/stress file floor.stl type 1
fix side two mesh/surface/stress file side.stl type 1
fix fold fold mesh/surface/stress file folded.stl type 1
fix walls all wall/gran model hertz tangential history mesh n_meshes 3 meshes floor side fold
fix px prim wall/gran model hertz tangential history primitive type 1 xplane 0.0
fix pz prim wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integ all nve/sphere
)";
  std::string cols = "step f_floor[1] f_floor[3] f_side[1] f_side[3] f_fold[1] f_fold[2] f_fold[3]";
  for (int k = 1; k <= 3; ++k)
    for (const char* f : {"x", "y", "z", "fx", "fz"}) {
      const std::string name = std::string(f) + std::to_string(k);
      s += "variable " + name + " equal " + f + "[" + std::to_string(k) + "]\n";
      cols += " v_" + name;
    }
  s += "thermo_style custom " + cols + "\nthermo_modify format float %.17g\nthermo 50\nrun 6000\n";
  dir.write("in.corner", s);
  const auto res = e2e::run(dir, {"-in", "in.corner"});
  REQUIRE_MESSAGE(res.exit_code == 0, res.err);
  const auto b = scenes::single_block(res);
  REQUIRE(b.rows.size() == 121);
  const auto last = [&](const std::string& c) {
    return b.rows.back()[static_cast<std::size_t>(b.column(c))];
  };
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const double w = m * 9.81 / std::sqrt(2.0);  // each wall's share [N]
  // Forces on the walls: the particle pushes the floor down and the side wall towards -x.
  // With friction the split between normal and friction force is statically indeterminate
  // (N + F = m g/√2 on each wall, equal F on both by the torque balance), so check the sums.
  CHECK(last("f_floor[1]") + last("f_side[1]") == doctest::Approx(-w).epsilon(1e-6));
  CHECK(last("f_floor[3]") + last("f_side[3]") == doctest::Approx(-w).epsilon(1e-6));
  CHECK(last("f_floor[3]") == doctest::Approx(last("f_side[1]")).epsilon(1e-6));
  CHECK(last("f_floor[3]") < -0.5 * w);  // each wall carries most of its share as normal force
  CHECK(last("f_side[1]") < -0.5 * w);
  CHECK(last("f_fold[1]") == doctest::Approx(-w).epsilon(1e-6));
  CHECK(last("f_fold[3]") == doctest::Approx(-w).epsilon(1e-6));
  CHECK(std::abs(last("f_fold[2]")) < 1e-9 * w);
  // both overlaps present: the centre sits inside r of both planes
  CHECK(last("v_x1") < r);
  CHECK(last("v_z1") < r);
  // the same path for all three, to round-off, over the whole run
  for (const char* f : {"x", "y", "z", "fx", "fz"}) {
    CAPTURE(f);
    const auto p3 = scenes::column(b, std::string("v_") + f + "3");
    const double scale = scenes::max_abs(p3);
    CHECK(scenes::max_diff(scenes::column(b, std::string("v_") + f + "1"), p3) <= 1e-12 * scale);
    CHECK(scenes::max_diff(scenes::column(b, std::string("v_") + f + "2"), p3) <= 1e-12 * scale);
  }
  MESSAGE("corner: f_floor[3] = " << last("f_floor[3]") << ", f_side[1] = " << last("f_side[1]")
                                  << ", f_fold = (" << last("f_fold[1]") << ", "
                                  << last("f_fold[3]") << "), expected " << -w);
}
