#include "fix/nve.h"

#include "fix/integrated_once.h"

namespace servodem::fix {

void Nve::init(core::Simulation& sim) { warn_if_integrated_twice(sim, *this); }

void Nve::initial_integrate(core::Simulation& sim) {
  core::Particles& p = sim.particles;
  const double dtf = 0.5 * sim.dt;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const double dtfm = dtf / p.mass[i];
    p.v[i] += dtfm * p.f[i];
    p.x[i] += sim.dt * p.v[i];
  }
}

void Nve::final_integrate(core::Simulation& sim) {
  core::Particles& p = sim.particles;
  const double dtf = 0.5 * sim.dt;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const double dtfm = dtf / p.mass[i];
    p.v[i] += dtfm * p.f[i];
  }
}

std::unique_ptr<core::Fix> make_nve(FixArgs& a) {
  a.args.expect_end();
  return std::make_unique<Nve>(a.id, a.groupbit);
}

}  // namespace servodem::fix
