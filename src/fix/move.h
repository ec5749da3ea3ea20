#pragma once
// `fix ID group move linear|wiggle|rotate|variable … [units box]`: prescribed particle motion
// (LAMMPS' fix move as LIGGGHTS 3.8 has it). Positions follow from each particle's unwrapped
// position when the fix was defined (its origin) and the time since then; a NULL component is
// integrated by velocity Verlet from the forces instead (translation only). Like any
// integrator it runs at its place among the fixes: a particle that nve/sphere integrates too
// gets both updates, in the order the fixes were defined, as in LIGGGHTS.
//   linear vx vy vz         x = x0 + v t                          [m/s]
//   wiggle Ax Ay Az period  x = x0 + A sin(2π t/period)           [m], [s]
//   rotate Px Py Pz Ax Ay Az period   about the axis through P    [m], [-], [s]; sets ω
//   variable v_dx v_dy v_dz v_vx v_vy v_vz  displacement [m] and velocity [m/s] from variables
// The definition step and the origins go into restart files, so a continued run is exact.

#include <array>
#include <unordered_map>
#include <vector>

#include "fix/force_component.h"

namespace servodem::fix {

struct MoveParams {
  enum class Style { linear, wiggle, rotate, variable };
  Style style = Style::linear;
  std::array<bool, 3> prescribed{};  ///< linear/wiggle: the component is not NULL
  Vec3 velocity;                     ///< linear [m/s]
  Vec3 amplitude;                    ///< wiggle [m]
  double period = 0;                 ///< wiggle, rotate [s]
  Vec3 point;                        ///< rotate: a point on the axis [m]
  Vec3 axis;                         ///< rotate: normalised at construction [-]
  /// variable: displacement [m] and velocity [m/s] variables (kind none = NULL).
  std::array<ForceComponent, 3> displacement, speed;
};

MoveParams parse_move(FixArgs& a);

class Move : public core::Fix {
 public:
  /// Records the origins of the group's particles and the definition step now.
  Move(std::string fix_id, std::uint32_t group_bit, MoveParams params, core::Simulation& sim);
  unsigned stages() const override {
    return core::stage_initial_integrate | core::stage_final_integrate;
  }
  void init(core::Simulation& sim) override;
  void initial_integrate(core::Simulation& sim) override;
  /// Half kick of the NULL components.
  void final_integrate(core::Simulation& sim) override;
  /// Carries the origins to the new local order; a particle that is new since gets the origin
  /// that puts it where it is now (LIGGGHTS; not possible for the variable style).
  void after_rebuild(core::Simulation& sim, const core::IndexRemap&) override { sync(sim); }

  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& w) const override;
  void read_restart(core::StateReader& r, int version) override;
  std::size_t memory_bytes() const override {
    return origin_.capacity() * sizeof(Vec3) + ids_.capacity() * sizeof(core::ParticleId);
  }

  std::int64_t time_origin() const { return time_origin_; }
  /// The origin of particle `i` (local index) [m].
  const Vec3& origin(std::size_t i) const { return origin_[i]; }

 private:
  void sync(core::Simulation& sim);
  Vec3 backed_up_origin(const core::Simulation& sim, std::size_t i) const;

  MoveParams params_;
  double omega_ = 0;                   ///< 2π/period [rad/s]
  std::int64_t time_origin_ = 0;       ///< step at definition
  std::vector<Vec3> origin_;           ///< by local index; (0,0,0) outside the group [m]
  std::vector<core::ParticleId> ids_;  ///< the order origin_ is in
  std::unordered_map<core::ParticleId, Vec3> restored_;  ///< from a restart file, until synced
};

std::unique_ptr<core::Fix> make_move(FixArgs& a);

}  // namespace servodem::fix
