#include "fix/integrated_once.h"

namespace servodem::fix {

bool is_particle_integrator(const core::Fix& f) {
  return f.style == "nve" || f.style == "nve/sphere" || f.style == "nve/limit" || f.style == "move";
}

void warn_if_integrated_twice(core::Simulation& sim, const core::Fix& self) {
  for (const auto& f : sim.fixes) {
    if (!is_particle_integrator(*f)) continue;
    if (f.get() != &self) return;  // the first integrator speaks for all
    break;
  }
  const core::Particles& p = sim.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    int count = 0;
    for (const auto& f : sim.fixes)
      if (is_particle_integrator(*f) && (p.mask[i] & f->groupbit)) ++count;
    if (count > 1) {
      sim.warn("One or more atoms are time integrated more than once");
      return;
    }
  }
}

}  // namespace servodem::fix
