#include "compute/pe.h"

namespace servodem::compute {

double ComputePe::scalar(core::Simulation& sim) {
  double e = 0;  // [J]
  if (fix_energy_)
    for (const auto& f : sim.fixes)
      if (f->thermo_energy && f->has_scalar()) e += f->scalar(sim);
  return e;
}

std::unique_ptr<core::Compute> make_pe(ComputeArgs& a) {
  if (a.groupbit != 1u) a.args.fail(a.style, "compute pe must use group all");
  const bool fix_energy = a.args.done();
  while (!a.args.done())
    a.args.choice("a compute pe term", {"pair", "bond", "angle", "dihedral", "improper", "kspace"});
  return std::make_unique<ComputePe>(a.id, fix_energy);
}

}  // namespace servodem::compute
