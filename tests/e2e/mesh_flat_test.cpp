// A flat mesh made of many triangles must act like a primitive plane: same overlap and force
// for a particle resting on a face, on a shared edge (axis-aligned or diagonal) and on shared
// corners of four and of eight triangles, and no jump in force when a particle rolls across
// edges and corners. Each mesh particle has a twin at the same place on `primitive zplane 0`;
// `pair_style none` lets the twins overlap, so both see exactly the same motion.
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

using scenes::num;

struct Twin {
  double x, y, vx, vy;
};

// Script with particles 1..n on the mesh and n+1..2n on the primitive plane.
std::string flat_script(const std::vector<Twin>& ps, int steps, int every, bool friction_history) {
  const double r = 0.002;
  const int n = static_cast<int>(ps.size());
  const std::string model =
      friction_history ? "model hertz tangential history" : "model hertz tangential no_history";
  std::string s = R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
region box block -0.05 0.05 -0.05 0.05 -0.01 0.05 units box
create_box 1 box
)";
  for (int pass = 0; pass < 2; ++pass)
    for (const Twin& p : ps)
      s += "create_atoms 1 single " + num(p.x) + " " + num(p.y) + " " + num(r) + "\n";
  s += "set type 1 diameter " + num(2 * r) + " density 2500\n";
  for (int k = 0; k < 2 * n; ++k) {
    const Twin& p = ps[static_cast<std::size_t>(k % n)];
    s += "set atom " + std::to_string(k + 1) + " vx " + num(p.vx) + " vy " + num(p.vy) + "\n";
  }
  std::string mesh_ids, plane_ids;
  for (int k = 1; k <= n; ++k) {
    mesh_ids += " " + std::to_string(k);
    plane_ids += " " + std::to_string(k + n);
  }
  s += "group onmesh id" + mesh_ids + "\ngroup onplane id" + plane_ids + "\n";
  s += scenes::materials(1, "0.5");
  s += "pair_style none\n";
  s += "timestep 1e-5\nneighbor 0.001 bin\nneigh_modify delay 0\n";
  s += "fix grav all gravity 9.81 vector 0 0 -1\n";
  s += "fix floor all mesh/surface/stress file floor.stl type 1 reference_point 0.013 -0.027 0.0\n";
  s += "fix wm onmesh wall/gran " + model + " mesh n_meshes 1 meshes floor\n";
  s += "fix wp onplane wall/gran " + model + " primitive type 1 zplane 0.0\n";
  s += "fix integ all nve/sphere\n";
  std::string cols = "step f_floor[3] f_floor[4] f_floor[5] f_floor[6]";
  for (int k = 1; k <= 2 * n; ++k) {
    const std::string id = std::to_string(k);
    for (const char* f : {"x", "y", "z", "vx", "vy", "fx", "fy", "fz", "omegax", "omegay"}) {
      s += std::string("variable ") + f + id + " equal " + f + "[" + id + "]\n";
      cols += std::string(" v_") + f + id;
    }
  }
  s += "thermo_style custom " + cols + "\nthermo_modify format float %.17g\nthermo " +
       std::to_string(every) + "\nrun " + std::to_string(steps) + "\n";
  return s;
}

scenes::Grid floor_grid() {
  scenes::Grid g;
  g.nx = g.ny = 8;
  g.x0 = g.y0 = -0.04;
  g.x1 = g.y1 = 0.04;
  return g;
}

// Compares every field of particle k (mesh) with its twin k+n (plane); returns the largest
// difference relative to the field's scale over the run.
double worst_relative(const e2e::ThermoBlock& b, int k, int n, const char* field) {
  const auto a = scenes::column(b, std::string("v_") + field + std::to_string(k));
  const auto t = scenes::column(b, std::string("v_") + field + std::to_string(k + n));
  const double scale = std::max(scenes::max_abs(t), 1e-300);
  return scenes::max_diff(a, t) / scale;
}

}  // namespace

TEST_CASE(
    "a particle resting on a face, edge or corner of a flat mesh feels the primitive plane's "
    "force") {
  const scenes::Grid g = floor_grid();
  const auto mid = [](const scenes::P& a, const scenes::P& b) {
    return scenes::P{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0};
  };
  const scenes::P edge = mid(g.vertex(6, 4), g.vertex(6, 5));  // axis-aligned shared edge
  const scenes::P diag = mid(g.vertex(1, 1), g.vertex(2, 2));  // diagonal shared edge
  const scenes::P corner8 = g.vertex(2, 6);                    // 8 triangles meet here
  const scenes::P corner4 = g.vertex(5, 2);                    // 4 triangles meet here
  const std::vector<Twin> ps{{0.0063, 0.0021, 0, 0},
                             {edge.x, edge.y, 0, 0},
                             {diag.x, diag.y, 0, 0},
                             {corner8.x, corner8.y, 0, 0},
                             {corner4.x, corner4.y, 0, 0}};
  const int n = static_cast<int>(ps.size());
  e2e::TempDir dir;
  dir.write("floor.stl", scenes::stl(g.triangles()));
  dir.write("in.rest", flat_script(ps, 4000, 20, true));
  const auto r = e2e::run(dir, {"-in", "in.rest"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto b = scenes::single_block(r);
  REQUIRE(b.rows.size() == 201);
  const double r0 = 0.002, m = 2500 * 4.0 / 3.0 * M_PI * r0 * r0 * r0;
  double worst_z = 0, worst_fz = 0;
  for (int k = 1; k <= n; ++k) {
    CAPTURE(k);
    worst_z = std::max(worst_z, worst_relative(b, k, n, "z"));
    worst_fz = std::max(worst_fz, worst_relative(b, k, n, "fz"));
    CHECK(worst_relative(b, k, n, "z") <= 1e-12);
    CHECK(worst_relative(b, k, n, "fz") <= 1e-12);
    // resting: overlap δ with kn·δ = m g, a few µm
    const double z_end =
        b.rows.back()[static_cast<std::size_t>(b.column("v_z" + std::to_string(k)))];
    CHECK(r0 - z_end > 1e-7);
    CHECK(r0 - z_end < 2e-5);
  }
  // The mesh's total force is the sum of the twins' wall forces (fz + m g), counted once each.
  const auto floor_z = scenes::column(b, "f_floor[3]");
  double worst = 0;
  for (std::size_t row = 0; row < b.rows.size(); ++row) {
    double sum = 0;
    for (int k = n + 1; k <= 2 * n; ++k)
      sum += b.rows[row][static_cast<std::size_t>(b.column("v_fz" + std::to_string(k)))] + m * 9.81;
    worst = std::max(worst, std::abs(floor_z[row] + sum));
  }
  CHECK(worst <= 1e-12 * n * m * 9.81);
  // Its torque about the reference point: each contact at (x, y, 0) pushes the floor down by
  // N = fz + m g of the twin, so τ = Σ (−(y − ry) N, (x − rx) N, 0).
  double worst_torque = 0, torque_scale = 0;
  const double rx = 0.013, ry = -0.027;
  for (std::size_t row = 0; row < b.rows.size(); ++row) {
    double tx = 0, ty = 0;
    for (int k = 1; k <= n; ++k) {
      const Twin& p = ps[static_cast<std::size_t>(k - 1)];
      const double nf =
          b.rows[row][static_cast<std::size_t>(b.column("v_fz" + std::to_string(k + n)))] +
          m * 9.81;
      tx -= (p.y - ry) * nf;
      ty += (p.x - rx) * nf;
    }
    const auto at = [&](const char* c) {
      return b.rows[row][static_cast<std::size_t>(b.column(c))];
    };
    worst_torque = std::max({worst_torque, std::abs(at("f_floor[4]") - tx),
                             std::abs(at("f_floor[5]") - ty), std::abs(at("f_floor[6]"))});
    torque_scale = std::max({torque_scale, std::abs(tx), std::abs(ty)});
  }
  CHECK(worst_torque <= 1e-12 * torque_scale);
  MESSAGE("flat mesh vs plane, resting: worst relative z "
          << worst_z << ", fz " << worst_fz << "; worst |f_floor[3] - sum| = " << worst
          << " N, torque " << worst_torque << " N m of " << torque_scale);
}

TEST_CASE("a particle rolling across triangle edges and corners feels no jump in force") {
  const scenes::Grid g = floor_grid();
  const scenes::P line = g.vertex(3, 0);
  // 1: diagonal path over faces, axis-aligned and diagonal edges and corners;
  // 2: straight along a grid line, i.e. on shared edges, through corners;
  // 3: along a diagonal line of the chessboard, through the 8-triangle corners.
  const scenes::P d0 = g.vertex(1, 1);
  const std::vector<Twin> ps{
      {-0.035, -0.031, 0.35, 0.22}, {line.x, -0.035, 0, 0.4}, {d0.x, d0.y, 0.3, 0.3}};
  const int n = static_cast<int>(ps.size());
  e2e::TempDir dir;
  dir.write("floor.stl", scenes::stl(g.triangles()));
  dir.write("in.roll", flat_script(ps, 12000, 10, true));
  const auto r = e2e::run(dir, {"-in", "in.roll"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto b = scenes::single_block(r);
  REQUIRE(b.rows.size() == 1201);
  double worst = 0;
  for (int k = 1; k <= n; ++k) {
    CAPTURE(k);
    for (const char* f : {"x", "y", "z", "vx", "vy", "fx", "fy", "fz", "omegax", "omegay"}) {
      CAPTURE(f);
      worst = std::max(worst, worst_relative(b, k, n, f));
      CHECK(worst_relative(b, k, n, f) <= 1e-12);
    }
    // it crossed several edges: travelled more than two cells
    const auto x = scenes::column(b, "v_x" + std::to_string(k));
    const auto y = scenes::column(b, "v_y" + std::to_string(k));
    CHECK(std::hypot(x.back() - x.front(), y.back() - y.front()) > 0.02);
  }
  MESSAGE("flat mesh vs plane, rolling: worst relative difference over all fields " << worst);
}
