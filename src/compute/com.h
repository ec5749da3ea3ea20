#pragma once
// `compute ID group com`: the group's centre of mass, a global vector of 3 [m], with positions
// unwrapped across periodic boundaries by their image flags (as LAMMPS' compute com).

#include <cstdint>
#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputeCom : public core::Compute {
 public:
  using core::Compute::Compute;
  int vector_size() const override { return 3; }
  /// Component i (0 x, 1 y, 2 z) of Σ m x / Σ m over the group [m]; 0 for an empty group.
  double vector(core::Simulation& sim, int i) override;

 private:
  std::int64_t computed_step_ = -1;  // the three components come from one pass per step
  std::size_t computed_count_ = 0;
  Vec3 centre_;
};

std::unique_ptr<core::Compute> make_com(ComputeArgs& a);

}  // namespace servodem::compute
