#include "compute/ke.h"

namespace servodem::compute {

double ComputeKe::scalar(core::Simulation& sim) {
  const core::Particles& p = sim.particles;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mask[i] & groupbit) e += p.mass[i] * norm2(p.v[i]);
  return 0.5 * e;
}

std::unique_ptr<core::Compute> make_ke(ComputeArgs& a) {
  if (!a.args.done()) a.args.accept("halfstep");
  a.args.expect_end();
  return std::make_unique<ComputeKe>(a.id, "ke", a.groupbit);
}

}  // namespace servodem::compute
