#pragma once
// `fix ID group viscous gamma [scale type ratio …]`: a drag -γ·v on each particle of the
// group after the other forces of each pass; γ [N s/m] per atom type, `scale` multiplies the
// base γ for one type (as LIGGGHTS: each scale starts from the base value).

#include <vector>

#include "fix/fix_args.h"

namespace servodem::fix {

struct ViscousParams {
  std::vector<double> gamma;  ///< by atom type 1..ntypes (index 0 unused) [N s/m]
};

ViscousParams parse_viscous(FixArgs& a);

class Viscous : public core::Fix {
 public:
  Viscous(std::string fix_id, std::uint32_t group_bit, ViscousParams params)
      : core::Fix(std::move(fix_id), "viscous", group_bit), params_(std::move(params)) {}
  unsigned stages() const override { return core::stage_post_force; }
  void post_force(core::Simulation& sim) override;
  void setup_force(core::Simulation& sim) override { post_force(sim); }
  const ViscousParams& params() const { return params_; }

 private:
  ViscousParams params_;
};

std::unique_ptr<core::Fix> make_viscous(FixArgs& a);

}  // namespace servodem::fix
