#pragma once
// `compute ID group stress/atom [ke] [pair] [fix] [virial] [bond|angle|dihedral|improper|kspace]`:
// each particle's stress times its volume [Pa·m³ = N·m], 6 columns xx yy zz xy xz yz, the
// negative of LAMMPS' per-atom virial: -(m v⊗v + Σ over its contacts ½ d⊗F), d = x_i - x_j,
// F the contact force on i. As LIGGGHTS 3.8: no keyword means ke and pair; wall and mesh
// contacts (fix wall/gran) add nothing, and the words for bonded and kspace terms are
// accepted and add nothing (a granular scene has none).

#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

struct StressAtomParams {
  bool ke = true;    ///< the kinetic term m v⊗v
  bool pair = true;  ///< the pair contact term
};

/// Reads the keywords after `stress/atom`.
StressAtomParams parse_stress_atom(script::ArgReader& args);

class ComputeStressAtom : public core::Compute {
 public:
  ComputeStressAtom(std::string id, std::uint32_t groupbit, StressAtomParams params)
      : core::Compute(std::move(id), "stress/atom", groupbit), params_(params) {}
  int peratom_columns() const override { return 6; }
  /// Column c (0 xx … 5 yz) of -(m v⊗v + pair virial) [N·m]; 0 outside the group.
  void peratom(core::Simulation& sim, int column, std::vector<double>& out) override;
  bool needs_pair_virial() const override { return params_.pair; }

 private:
  StressAtomParams params_;
};

std::unique_ptr<core::Compute> make_stress_atom(ComputeArgs& a);

}  // namespace servodem::compute
