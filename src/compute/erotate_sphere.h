#pragma once
// `compute ID group erotate/sphere [halfstep]`: the rotational kinetic energy of the group.

#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputeErotateSphere : public core::Compute {
 public:
  using core::Compute::Compute;
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;  ///< ½ Σ (2/5) m r² ω² over the group [J]
  bool extensive() const override { return true; }
};

std::unique_ptr<core::Compute> make_erotate_sphere(ComputeArgs& a);

}  // namespace servodem::compute
