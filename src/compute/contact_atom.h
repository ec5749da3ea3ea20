#pragma once
// `compute ID group contact/atom [skin S]`: each particle's number of touching particles, as
// LIGGGHTS 3.8 counts them: particle–particle pairs only (walls and meshes are not counted),
// a pair counting when centre distance <= r_i + r_j + S (S [m], default 0) and its first
// particle is in the group; both particles of such a pair count it.

#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

class ComputeContactAtom : public core::Compute {
 public:
  ComputeContactAtom(std::string id, std::uint32_t groupbit, double skin)
      : core::Compute(std::move(id), "contact/atom", groupbit), skin_(skin) {}
  /// Run start: a pair style must exist (LIGGGHTS' check).
  void init(core::Simulation& sim) override;
  int peratom_columns() const override { return 1; }
  /// Contacts of each local particle [-], counted now from the pair list.
  void peratom(core::Simulation& sim, int column, std::vector<double>& out) override;

 private:
  double skin_;  // [m]
};

std::unique_ptr<core::Compute> make_contact_atom(ComputeArgs& a);

}  // namespace servodem::compute
