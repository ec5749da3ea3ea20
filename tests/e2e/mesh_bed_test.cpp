// A settled bed on a mesh floor made of many triangles, inside frictionless side walls (a
// second material type with μ = 0 against the particles): the side walls can only push
// sideways, so the floor carries the whole weight. fix mesh/surface/stress must report that
// force (each contact counted once across shared edges and corners) and the weight's moment
// about its reference point.
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

using scenes::num;

// 5 × 5 × 8 spheres of radius 1.8–2.0 mm on a jittered lattice (deterministic jitter).
std::string bed_data(double half) {
  std::string atoms;
  int id = 0;
  unsigned state = 12345u;
  const auto jitter = [&state] {
    state = state * 1103515245u + 12345u;
    return ((state >> 8) % 1000) / 1000.0 - 0.5;  // [-0.5, 0.5)
  };
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) {
        const double r = 0.0019 + 0.0002 * jitter();
        const double x = -0.0088 + 0.0044 * i + 0.0006 * jitter();
        const double y = -0.0088 + 0.0044 * j + 0.0006 * jitter();
        const double z = 0.0025 + 0.0044 * k;
        ++id;
        atoms += std::to_string(id) + " 1 " + num(2 * r) + " 2500 " + num(x) + " " + num(y) + " " +
                 num(z) + " 0 0 0\n";
      }
  return "bed for the mesh floor test\n\n" + std::to_string(id) + " atoms\n2 atom types\n\n" +
         num(-half) + " " + num(half) + " xlo xhi\n" + num(-half) + " " + num(half) +
         " ylo yhi\n-0.001 0.06 zlo zhi\n\nAtoms\n\n" + atoms;
}

}  // namespace

TEST_CASE(
    "a settled bed on a mesh floor: the floor force is the weight and its torque the weight's "
    "moment") {
  const double half = 0.0115;  // side walls at ±half [m]
  // Reference point well off the bed. The frictionless side walls push sideways at the height
  // of their contacts, so the bed's moment balance reads τ_floor = τ_weight − Σ z_c × F_side;
  // that remainder does not depend on the reference point (about 7e-5 N m here, 2.4 % of the
  // weight's moment about a point 3 cm away), so a point 20 cm away keeps it below 0.5 %.
  // mesh_flat_test checks the torque of single contacts exactly.
  const double rx = 0.2, ry = -0.15;
  scenes::Grid g;
  g.nx = g.ny = 6;
  g.x0 = g.y0 = -half;
  g.x1 = g.y1 = half;
  e2e::TempDir dir;
  dir.write("floor.stl", scenes::stl(g.triangles()));
  dir.write("bed.data", bed_data(half));
  const std::string model = "model hertz tangential history";
  std::string s = R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
read_data bed.data
)";
  // type 1: particles and floor; type 2: the side walls, frictionless against type 1
  s += scenes::materials(2, "0.5 0.0 0.0 0.0");
  s += "pair_style gran " + model +
       "\npair_coeff * *\ntimestep 2e-5\nneighbor 0.001 bin\nneigh_modify delay 0\n";
  s += "fix grav all gravity 9.81 vector 0 0 -1\n";
  s += "fix floor all mesh/surface/stress file floor.stl type 1 reference_point " + num(rx) + " " +
       num(ry) + " 0\n";
  s += "fix wf all wall/gran " + model + " mesh n_meshes 1 meshes floor\n";
  s += "fix xw1 all wall/gran " + model + " primitive type 2 xplane " + num(-half) + "\n";
  s += "fix xw2 all wall/gran " + model + " primitive type 2 xplane " + num(half) + "\n";
  s += "fix yw1 all wall/gran " + model + " primitive type 2 yplane " + num(-half) + "\n";
  s += "fix yw2 all wall/gran " + model + " primitive type 2 yplane " + num(half) + "\n";
  s += R"(fix integ all nve/sphere
variable mx atom mass*x
variable my atom mass*y
compute red all reduce sum mass v_mx v_my
thermo_style custom step atoms ke c_red[1] c_red[2] c_red[3] f_floor[1] f_floor[2] f_floor[3] f_floor[4] f_floor[5] f_floor[6] f_floor[7] f_floor[8]
thermo_modify format float %.17g
thermo 5000
run 30000
)";
  dir.write("in.bed", s);
  const auto res = e2e::run(dir, {"-in", "in.bed"});
  REQUIRE_MESSAGE(res.exit_code == 0, res.err);
  const auto b = scenes::single_block(res);
  REQUIRE(!b.rows.empty());
  const auto last = [&](const std::string& c) {
    const int k = b.column(c);
    REQUIRE(k >= 0);
    return b.rows.back()[static_cast<std::size_t>(k)];
  };
  CHECK(last("Atoms") == 200);
  const double gacc = 9.81, mass = last("c_red[1]");
  const double weight = gacc * mass;
  // Moment of the weight (0, 0, −m g) at x about the reference point r: (x − r) × F.
  const double tx = -gacc * (last("c_red[3]") - ry * mass);
  const double ty = gacc * (last("c_red[2]") - rx * mass);
  CHECK(last("KinEng") < 1e-6 * weight * 0.001);  // settled: ke below a µm of fall
  CHECK(last("f_floor[7]") == rx);
  CHECK(last("f_floor[8]") == ry);
  const double fz = -last("f_floor[3]");
  CHECK(std::abs(fz - weight) <= 0.005 * weight);
  CHECK(std::abs(last("f_floor[4]") - tx) <= 0.005 * std::abs(tx));
  CHECK(std::abs(last("f_floor[5]") - ty) <= 0.005 * std::abs(ty));
  // τz comes from the floor's net friction force F (balanced by unequal side walls), acting
  // near the bed's centre: τz ≈ (0 − r) × F
  const double tz = -rx * last("f_floor[2]") + ry * last("f_floor[1]");
  CHECK(std::abs(last("f_floor[6]") - tz) <= 0.005 * std::hypot(tx, ty));
  MESSAGE("bed on a mesh floor: weight "
          << weight << " N, floor force " << fz << " N (" << (fz / weight - 1) * 100
          << " %); torque (" << last("f_floor[4]") << ", " << last("f_floor[5]") << ", "
          << last("f_floor[6]") << ") N m vs weight moment (" << tx << ", " << ty << ", 0): "
          << (last("f_floor[4]") / tx - 1) * 100 << " %, " << (last("f_floor[5]") / ty - 1) * 100
          << " %; floor friction (" << last("f_floor[1]") << ", " << last("f_floor[2]") << ") N");
}
