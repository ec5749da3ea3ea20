#pragma once
// `fix ID group nve/sphere`: velocity Verlet for translation and rotation of spheres.

#include "fix/fix_args.h"

namespace servodem::fix {

class NveSphere : public core::Fix {
 public:
  NveSphere(std::string fix_id, std::uint32_t group_bit)
      : core::Fix(std::move(fix_id), "nve/sphere", group_bit) {}
  unsigned stages() const override {
    return core::stage_initial_integrate | core::stage_final_integrate;
  }
  void init(core::Simulation& sim) override;
  /// v += dt/2·f/m; x += dt·v; ω += dt/2·τ/I.
  void initial_integrate(core::Simulation& sim) override;
  /// v += dt/2·f/m; ω += dt/2·τ/I.
  void final_integrate(core::Simulation& sim) override;
};

std::unique_ptr<core::Fix> make_nve_sphere(FixArgs& a);

}  // namespace servodem::fix
