#include "compute/com.h"

namespace servodem::compute {

double ComputeCom::vector(core::Simulation& sim, int i) {
  const core::Particles& p = sim.particles;
  // thermo asks for the components one at a time: inside a run, sum once per step (between
  // runs a command may move particles without a step).
  if (!sim.running || computed_step_ != sim.step || computed_count_ != p.size()) {
    Vec3 weighted;
    double mass = 0;  // [kg]
    const Vec3 length{sim.box.length(0), sim.box.length(1), sim.box.length(2)};
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (!(p.mask[k] & groupbit)) continue;
      mass += p.mass[k];
      for (int d = 0; d < 3; ++d)
        weighted[d] += p.mass[k] * (p.x[k][d] + p.image[k][d] * length[d]);
    }
    centre_ = mass > 0 ? weighted * (1.0 / mass) : Vec3{};
    computed_step_ = sim.step;
    computed_count_ = p.size();
  }
  return centre_[i];
}

std::unique_ptr<core::Compute> make_com(ComputeArgs& a) {
  a.args.expect_end();
  return std::make_unique<ComputeCom>(a.id, "com", a.groupbit);
}

}  // namespace servodem::compute
