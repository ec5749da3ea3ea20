#include "compute/erotate_sphere.h"

namespace servodem::compute {

double ComputeErotateSphere::scalar(core::Simulation& sim) {
  const core::Particles& p = sim.particles;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mask[i] & groupbit) e += 0.4 * p.mass[i] * p.radius[i] * p.radius[i] * norm2(p.omega[i]);
  return 0.5 * e;
}

std::unique_ptr<core::Compute> make_erotate_sphere(ComputeArgs& a) {
  if (!a.args.done()) a.args.accept("halfstep");
  a.args.expect_end();
  return std::make_unique<ComputeErotateSphere>(a.id, "erotate/sphere", a.groupbit);
}

}  // namespace servodem::compute
