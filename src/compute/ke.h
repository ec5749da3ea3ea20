#pragma once
// `compute ID group ke [halfstep]`: the translational kinetic energy of the group.

#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputeKe : public core::Compute {
 public:
  using core::Compute::Compute;
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;  ///< ½ Σ m v² over the group [J]
  bool extensive() const override { return true; }
};

std::unique_ptr<core::Compute> make_ke(ComputeArgs& a);

}  // namespace servodem::compute
