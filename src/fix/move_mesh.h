#pragma once
// `fix ID group move/mesh mesh MESHID linear vx vy vz | wiggle amplitude Ax Ay Az period P |
// rotate origin x y z axis ax ay az period P | riggle origin … axis … period P amplitude A`:
// moves a mesh/surface incrementally every step (LIGGGHTS' move/mesh). Each mover adds its
// velocity field to the mesh's node velocities; the first mover on a mesh zeroes them at the
// start of each step, so several movers on one mesh add up.

#include <memory>
#include <string>

#include "fix/fix_args.h"
#include "fix/mesh_surface.h"
#include "mesh/tri_mesh.h"

namespace servodem::fix {

enum class MeshMotionKind { linear, wiggle, rotate, riggle };

/// One rigid motion, as written on the fix line.
struct MeshMotion {
  MeshMotionKind kind = MeshMotionKind::linear;
  Vec3 velocity;             ///< linear: constant velocity [m/s]
  Vec3 amplitude;            ///< wiggle: displacement amplitude [m]
  Vec3 origin;               ///< rotate, riggle: a point on the axis [m]
  Vec3 axis{0, 0, 1};        ///< rotate, riggle: unit axis (right-hand rule) [-]
  double period = 1;         ///< wiggle, rotate, riggle: period P [s]
  double amplitude_rad = 0;  ///< riggle: angular amplitude [rad] (written in degrees)

  double omega() const;  ///< 2π/P [rad/s]

  /// Moves `mesh` by one step of `dt` [s] ending at `time` [s] after the fix was created and
  /// adds this motion's velocity at the moved nodes to the node velocities (spec: linear
  /// dx = v·dt; wiggle v = A·ω·cos(ωt); rotate dφ = ω·dt; riggle dφ = ω·A·cos(ωt)·dt).
  /// `refresh` recomputes the orientation data after a translation, so the mesh geometry is
  /// always a function of the current nodes alone (what a restart stores).
  void step(mesh::TriMesh& mesh, double time, double dt, bool refresh) const;
  /// Adds this motion's velocity field at time `time` [s] to the node velocities.
  void add_velocity(mesh::TriMesh& mesh, double time) const;
  bool rotates() const { return kind == MeshMotionKind::rotate || kind == MeshMotionKind::riggle; }
};

struct MoveMeshParams {
  std::string mesh_id;
  SourceSpan mesh_span;
  MeshMotion motion;
};

MoveMeshParams parse_move_mesh(FixArgs& a);

class MoveMesh : public core::Fix {
 public:
  MoveMesh(FixArgs& a, MoveMeshParams params);

  unsigned stages() const override { return core::stage_initial_integrate; }
  void init(core::Simulation& sim) override;
  void initial_integrate(core::Simulation& sim) override;

  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  const MoveMeshParams& params() const { return params_; }
  /// Time since the fix was created [s].
  double time() const { return time_; }
  /// Whether this is the first (last) mover of its mesh in fix order (valid after init).
  bool first_on_mesh() const { return first_; }
  bool last_on_mesh() const { return last_; }

 private:
  MeshSurface* find_mesh() const;

  core::Simulation& sim_;
  MoveMeshParams params_;
  MeshSurface* mesh_ = nullptr;  // looked up by id at each run start
  bool first_ = true, last_ = true;
  double time_ = 0;
};

/// Number of move/mesh fixes in `sim` that move the mesh fix with id `mesh_id` (see
/// MeshSurface::count_movers, which adds a mesh that moves itself).
int count_mesh_movers(const core::Simulation& sim, const std::string& mesh_id);

std::unique_ptr<core::Fix> make_move_mesh(FixArgs& a);

}  // namespace servodem::fix
