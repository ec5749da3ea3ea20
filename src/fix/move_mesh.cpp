#include "fix/move_mesh.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace servodem::fix {

double MeshMotion::omega() const { return 2.0 * M_PI / period; }

void MeshMotion::add_velocity(mesh::TriMesh& mesh, double time) const {
  const double w = omega();
  switch (kind) {
    case MeshMotionKind::linear:
      mesh.add_rigid_velocity(velocity, Vec3{}, Vec3{});
      break;
    case MeshMotionKind::wiggle:
      mesh.add_rigid_velocity((w * std::cos(w * time)) * amplitude, Vec3{}, Vec3{});
      break;
    case MeshMotionKind::rotate:
      mesh.add_rigid_velocity(Vec3{}, w * axis, origin);
      break;
    case MeshMotionKind::riggle:
      mesh.add_rigid_velocity(Vec3{}, (w * amplitude_rad * std::cos(w * time)) * axis, origin);
      break;
  }
}

void MeshMotion::step(mesh::TriMesh& mesh, double time, double dt, bool refresh) const {
  const double w = omega();
  switch (kind) {
    case MeshMotionKind::linear:
      mesh.incremental_translate(dt * velocity);
      break;
    case MeshMotionKind::wiggle:
      mesh.incremental_translate((dt * w * std::cos(w * time)) * amplitude);
      break;
    case MeshMotionKind::rotate:
      mesh.incremental_rotate(axis, origin, w * dt);
      break;
    case MeshMotionKind::riggle:
      mesh.incremental_rotate(axis, origin, w * amplitude_rad * std::cos(w * time) * dt);
      break;
  }
  // A zero-angle rotation recomputes normals, edges and barycentric gradients from the
  // current nodes (a translation alone keeps those of the nodes they were last computed at).
  if (refresh && !rotates()) mesh.incremental_rotate(Vec3{0, 0, 1}, Vec3{}, 0.0);
  add_velocity(mesh, time);
}

MoveMeshParams parse_move_mesh(FixArgs& a) {
  MoveMeshParams p;
  script::ArgReader& args = a.args;
  if (!args.accept("mesh")) args.fail_expected("keyword 'mesh'");
  const script::Word& mesh_word = args.next("a mesh fix ID");
  p.mesh_id = mesh_word.text;
  p.mesh_span = mesh_word.span;
  core::Fix* f = a.sim.find_fix(p.mesh_id);
  if (!f) args.fail(mesh_word, "fix move/mesh: " + unknown_mesh_fix_message(a.sim, p.mesh_id));
  auto* ms = dynamic_cast<MeshSurface*>(f);
  if (!ms)
    args.fail(mesh_word, fmt::format("fix move/mesh: fix '{}' is not a mesh/surface", p.mesh_id));
  if (ms->params().has_surface_vel || ms->params().has_surface_ang_vel)
    args.fail(mesh_word,
              fmt::format("fix move/mesh: cannot move mesh '{}', which uses 'surface_vel' or "
                          "'surface_ang_vel' (its surface velocity is set once, not each step)",
                          p.mesh_id));
  const std::string style = args.choice("a mesh movement type",
                                        {"linear", "wiggle", "rotate", "riggle", "linear/variable",
                                         "rotate/variable", "viblin", "vibrot"});
  MeshMotion& m = p.motion;
  const auto period = [&] {
    if (!args.accept("period")) args.fail_expected("keyword 'period'");
    m.period = args.number("a period in time units");
    if (!(m.period > 0)) args.fail(args.previous(), "the period must be > 0");
  };
  const auto origin_axis = [&] {
    if (!args.accept("origin")) args.fail_expected("keyword 'origin'");
    m.origin = args.vec3("an origin coordinate");
    if (!args.accept("axis")) args.fail_expected("keyword 'axis'");
    m.axis = args.vec3("an axis component");
    const double len = norm(m.axis);
    if (!(len > 0)) args.fail(args.previous(), "the rotation axis has zero length");
    m.axis /= len;
  };
  if (style == "linear") {
    m.kind = MeshMotionKind::linear;
    m.velocity = args.vec3("a velocity component");
  } else if (style == "wiggle") {
    m.kind = MeshMotionKind::wiggle;
    if (!args.accept("amplitude")) args.fail_expected("keyword 'amplitude'");
    m.amplitude = args.vec3("an amplitude component");
    period();
  } else if (style == "rotate") {
    m.kind = MeshMotionKind::rotate;
    origin_axis();
    period();
  } else if (style == "riggle") {
    m.kind = MeshMotionKind::riggle;
    origin_axis();
    period();
    if (!args.accept("amplitude")) args.fail_expected("keyword 'amplitude'");
    m.amplitude_rad = args.number("an amplitude in degrees") * M_PI / 180.0;
  } else {
    args.fail(args.previous(),
              fmt::format("move/mesh style '{}' is not supported by servodem (available: linear, "
                          "wiggle, rotate, riggle)",
                          style));
  }
  args.expect_end();
  return p;
}

MoveMesh::MoveMesh(FixArgs& a, MoveMeshParams params)
    : core::Fix(a.id, "move/mesh", a.groupbit), sim_(a.sim), params_(std::move(params)) {
  defined_at = a.defined_at;
}

MeshSurface* MoveMesh::find_mesh() const {
  return dynamic_cast<MeshSurface*>(sim_.find_fix(params_.mesh_id));
}

int count_mesh_movers(const core::Simulation& sim, const std::string& mesh_id) {
  int n = 0;
  for (const auto& f : sim.fixes)
    if (auto* m = dynamic_cast<const MoveMesh*>(f.get()); m && m->params().mesh_id == mesh_id) ++n;
  return n;
}

void MoveMesh::init(core::Simulation& sim) {
  mesh_ = find_mesh();
  if (!mesh_)
    setup_error(
        fmt::format("fix {} move/mesh: the mesh fix '{}' no longer exists (or is no mesh/surface)",
                    id, params_.mesh_id),
        defined_at);
  const MoveMesh* first = nullptr;
  const MoveMesh* last = nullptr;
  for (const auto& f : sim.fixes)
    if (auto* m = dynamic_cast<const MoveMesh*>(f.get());
        m && m->params_.mesh_id == params_.mesh_id) {
      if (!first) first = m;
      last = m;
    }
  first_ = first == this;
  last_ = last == this;
  // The mesh counts its movers in its own init (MeshSurface::count_movers).
}

void MoveMesh::initial_integrate(core::Simulation& sim) {
  time_ += sim.dt;
  mesh::TriMesh& tm = mesh_->mesh();
  if (first_) tm.zero_velocities();
  params_.motion.step(tm, time_, sim.dt, last_);
  if (last_) mesh_->check_inside_box(sim);
}

void MoveMesh::write_restart(core::StateWriter& out) const {
  out.put_double(time_);
  const MeshSurface* ms = find_mesh();
  if (!ms) {
    out.put_i32(-1);
    return;
  }
  const mesh::TriMesh& tm = ms->mesh();
  out.put_i32(tm.size());
  out.put_vec3s(tm.nodes());
}

void MoveMesh::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: move/mesh section version {} is newer than this servodem reads (1)",
                         in.what(), version));
  time_ = in.get_double();
  const int n = in.get_i32();
  if (n < 0) return;
  std::vector<Vec3> nodes = in.get_vec3s();
  for (const Vec3& node : nodes)
    if (!(std::isfinite(node.x) && std::isfinite(node.y) && std::isfinite(node.z)) ||
        std::max({std::abs(node.x), std::abs(node.y), std::abs(node.z)}) >= 1e15)
      io_error(fmt::format("{}: fix {} holds a non-finite or impossible mesh node", in.what(), id));
  if (!std::isfinite(time_))
    io_error(fmt::format("{}: fix {} holds a non-finite time", in.what(), id));
  if (nodes.size() != static_cast<std::size_t>(n) * 3)
    io_error(fmt::format("{}: move/mesh section holds {} nodes for {} triangles", in.what(),
                         nodes.size(), n));
  MeshSurface* ms = find_mesh();
  if (!ms)
    setup_error(
        fmt::format("fix {} move/mesh: the mesh fix '{}' no longer exists", id, params_.mesh_id),
        defined_at);
  mesh::TriMesh& tm = ms->mesh();
  if (n != tm.size())
    setup_error(fmt::format("fix {} move/mesh: the restart file holds a mesh of {} triangle(s) but "
                            "mesh '{}' has {}",
                            id, n, params_.mesh_id, tm.size()),
                defined_at);
  if (std::equal(nodes.begin(), nodes.end(), tm.nodes().begin()))
    return;  // another mover restored it
  // The geometry is a function of the nodes alone (step() refreshes it), so rebuilding the
  // mesh from the stored nodes continues the run exactly.
  std::vector<int> file_index(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) file_index[static_cast<std::size_t>(t)] = tm.file_index(t);
  mesh::TriMesh restored(std::move(nodes), tm.precision(), tm.curvature_cos(),
                         std::move(file_index));
  restored.source = tm.source;
  tm = std::move(restored);
}

std::unique_ptr<core::Fix> make_move_mesh(FixArgs& a) {
  auto params = parse_move_mesh(a);
  return std::make_unique<MoveMesh>(a, std::move(params));
}

}  // namespace servodem::fix
