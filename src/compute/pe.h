#pragma once
// `compute ID all pe [pair|bond|angle|dihedral|improper|kspace…]`: the potential energy [J].
// Granular pair styles tally no energy, so it is the sum of the scalars of the fixes given
// `fix_modify ID energy yes` (gravity: -Σ m g·x), counted only without keywords, as LIGGGHTS
// 3.8; the keywords then name terms a granular scene does not have (0).

#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputePe : public core::Compute {
 public:
  ComputePe(std::string id, bool fix_energy)
      : core::Compute(std::move(id), "pe", 1u), fix_energy_(fix_energy) {}
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;  ///< [J]
  bool extensive() const override { return true; }

 private:
  bool fix_energy_;  // no keywords: add the fixes' thermo energy
};

std::unique_ptr<core::Compute> make_pe(ComputeArgs& a);

}  // namespace servodem::compute
