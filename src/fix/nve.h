#pragma once
// `fix ID group nve`: velocity Verlet for translation only; angular velocities stay as they
// are (LIGGGHTS 3.8's nve on granular atoms, which uses the per-particle mass).

#include "fix/fix_args.h"

namespace servodem::fix {

class Nve : public core::Fix {
 public:
  Nve(std::string fix_id, std::uint32_t group_bit)
      : core::Fix(std::move(fix_id), "nve", group_bit) {}
  unsigned stages() const override {
    return core::stage_initial_integrate | core::stage_final_integrate;
  }
  void init(core::Simulation& sim) override;
  /// v += dt/2·f/m; x += dt·v.
  void initial_integrate(core::Simulation& sim) override;
  /// v += dt/2·f/m.
  void final_integrate(core::Simulation& sim) override;
};

std::unique_ptr<core::Fix> make_nve(FixArgs& a);

}  // namespace servodem::fix
