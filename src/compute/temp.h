#pragma once
// `compute ID group temp`: the group's translational temperature T = 2 KE / (dof k_B) [K], with
// dof = 3 N - 3 (LIGGGHTS 3.8 for granular spheres: the rotation is not counted, and the
// centre of mass's 3 are taken off), N counted at each run's start; 0 when dof ≤ 0. Its
// vector is the kinetic tensor Σ m v⊗v [J]: xx yy zz xy xz yz.

#include <cstdint>
#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputeTemp : public core::Compute {
 public:
  using core::Compute::Compute;
  void init(core::Simulation& sim) override;
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;  ///< [K]
  int vector_size() const override { return 6; }
  double vector(core::Simulation& sim, int i) override;  ///< [J]

 private:
  double dof_ = 0;
  bool counted_ = false;  // dof_ is set (by init, or by the first use before any run)
};

std::unique_ptr<core::Compute> make_temp(ComputeArgs& a);

}  // namespace servodem::compute
