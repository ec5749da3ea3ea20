// The move/mesh kinematics (MeshMotion::step) on a small mesh: where the nodes land and what
// velocity they carry, for each motion and for two motions superposed.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "fix/move_mesh.h"

using servodem::Vec3;
using servodem::fix::MeshMotion;
using servodem::fix::MeshMotionKind;

namespace {

// The unit square [1, 2] x [0, 1] at z = 0 as two triangles.
servodem::mesh::TriMesh square() {
  return servodem::mesh::TriMesh(
      std::vector<Vec3>{{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 0, 0}, {2, 1, 0}, {1, 1, 0}});
}

double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }

void run(const MeshMotion& m, servodem::mesh::TriMesh& mesh, int steps, double dt) {
  double t = 0;
  for (int s = 0; s < steps; ++s) {
    t += dt;
    mesh.zero_velocities();
    m.step(mesh, t, dt, true);
  }
}

}  // namespace

TEST_CASE("move/mesh linear moves the nodes by v t and gives them velocity v") {
  auto mesh = square();
  MeshMotion m;
  m.kind = MeshMotionKind::linear;
  m.velocity = {1.0, -2.0, 0.5};
  run(m, mesh, 1000, 1e-4);
  CHECK(distance(mesh.node(0, 1), Vec3{2.1, -0.2, 0.05}) < 1e-12);
  CHECK(distance(mesh.node_velocity(1, 2), m.velocity) == 0.0);
  CHECK(distance(mesh.normal(0), Vec3{0, 0, 1}) < 1e-15);
  CHECK(mesh.bounding_box().lo.x == doctest::Approx(1.1));
}

TEST_CASE("move/mesh rotate turns the nodes about the axis through the origin") {
  auto mesh = square();
  MeshMotion m;
  m.kind = MeshMotionKind::rotate;
  m.origin = {1, 0, 0};
  m.axis = {0, 0, 1};
  m.period = 0.4;
  run(m, mesh, 1000, 1e-4);                                 // a quarter turn
  CHECK(distance(mesh.node(0, 1), Vec3{1, 1, 0}) < 1e-12);  // (2,0,0) → (1,1,0)
  CHECK(distance(mesh.node(0, 2), Vec3{0, 1, 0}) < 1e-12);  // (2,1,0) → (0,1,0)
  const double w = 2 * M_PI / 0.4;
  // v = ω a × (x − origin) at the moved node (1,1,0): ω ẑ × ŷ = −ω x̂
  CHECK(distance(mesh.node_velocity(0, 1), Vec3{-w, 0, 0}) < 1e-9);
  CHECK(distance(mesh.normal(1), Vec3{0, 0, 1}) < 1e-15);
  run(m, mesh, 3000, 1e-4);  // the rest of the turn
  CHECK(distance(mesh.node(0, 1), Vec3{2, 0, 0}) < 1e-12);
}

TEST_CASE("move/mesh wiggle and riggle come back after a period, with the right velocity") {
  const double a = 0.01, period = 0.1, dt = 1e-4, w = 2 * M_PI / period;
  auto mesh = square();
  MeshMotion m;
  m.kind = MeshMotionKind::wiggle;
  m.amplitude = {0, 0, a};
  m.period = period;
  run(m, mesh, 250, dt);  // a quarter period: x ≈ A sin(ω t) to O(dt)
  CHECK(mesh.node(0, 0).z == doctest::Approx(a).epsilon(0.01));
  CHECK(mesh.node_velocity(0, 0).z ==
        doctest::Approx(a * w * std::cos(w * 250 * dt)).epsilon(1e-9));
  auto back = square();
  // sum over a full period of cos(ω k dt) vanishes: the mesh returns to its start
  MeshMotion m2 = m;
  run(m2, back, 1000, dt);
  CHECK(std::abs(back.node(0, 0).z) < 1e-13);

  auto rig = square();
  MeshMotion r;
  r.kind = MeshMotionKind::riggle;
  r.origin = {1, 0, 0};
  r.axis = {0, 1, 0};
  r.period = period;
  r.amplitude_rad = 10 * M_PI / 180;
  run(r, rig, 250, dt);                             // a quarter period: turned by ≈ A about y
  const Vec3 tip = rig.node(0, 1) - Vec3{1, 0, 0};  // was (1, 0, 0)
  CHECK(std::atan2(-tip.z, tip.x) == doctest::Approx(r.amplitude_rad).epsilon(0.01));
  auto rig2 = square();
  run(r, rig2, 1000, dt);
  CHECK(distance(rig2.node(0, 1), Vec3{2, 0, 0}) < 1e-12);
}

TEST_CASE("two motions on one mesh add their velocities; only the first zeroes them") {
  auto mesh = square();
  MeshMotion lin;
  lin.kind = MeshMotionKind::linear;
  lin.velocity = {0.5, 0, 0};
  MeshMotion rot;
  rot.kind = MeshMotionKind::rotate;
  rot.origin = {1, 0, 0};
  rot.axis = {0, 0, 1};
  rot.period = 1.0;
  mesh.zero_velocities();
  lin.step(mesh, 1e-4, 1e-4, false);
  rot.step(mesh, 1e-4, 1e-4, true);
  const Vec3 x = mesh.node(0, 1);
  const Vec3 expect = lin.velocity + cross(2 * M_PI * Vec3{0, 0, 1}, x - rot.origin);
  CHECK(distance(mesh.node_velocity(0, 1), expect) < 1e-12);
}
