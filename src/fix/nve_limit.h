#pragma once
// `fix ID group nve/limit absolute|radius_ratio xmax`: velocity Verlet for translation that
// caps the distance a particle moves in one step at xmax [m] (`absolute`) or at xmax times its
// radius [-] (`radius_ratio`), by scaling the velocity after each half kick; angular
// velocities stay as they are (LIGGGHTS 3.8). Global scalar: how many times a velocity was
// capped since the run started (extensive).

#include "fix/fix_args.h"

namespace servodem::fix {

struct NveLimitParams {
  bool radius_ratio = false;
  double xmax = 0;  ///< [m], or [-] relative to the radius
};

NveLimitParams parse_nve_limit(FixArgs& a);

class NveLimit : public core::Fix {
 public:
  NveLimit(std::string fix_id, std::uint32_t group_bit, NveLimitParams params)
      : core::Fix(std::move(fix_id), "nve/limit", group_bit), params_(params) {}
  unsigned stages() const override {
    return core::stage_initial_integrate | core::stage_final_integrate;
  }
  /// Resets the count, as LIGGGHTS does at each run's set-up.
  void init(core::Simulation& sim) override;
  void initial_integrate(core::Simulation& sim) override { kick(sim, true); }
  void final_integrate(core::Simulation& sim) override { kick(sim, false); }
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation&) override { return static_cast<double>(count_); }
  /// The count is extensive in LIGGGHTS: `thermo_modify norm yes` divides it by the atoms.
  bool vector_extensive() const override { return true; }

 private:
  void kick(core::Simulation& sim, bool drift);
  NveLimitParams params_;
  std::int64_t count_ = 0;
};

std::unique_ptr<core::Fix> make_nve_limit(FixArgs& a);

}  // namespace servodem::fix
