#include "fix/viscous.h"

#include <fmt/format.h>

namespace servodem::fix {

ViscousParams parse_viscous(FixArgs& a) {
  ViscousParams p;
  const double gamma = a.args.number("the damping coefficient gamma");
  p.gamma.assign(static_cast<std::size_t>(a.sim.ntypes) + 1, gamma);
  while (!a.args.done()) {
    a.args.choice("a viscous keyword", {"scale"});
    const long long type = a.args.integer("an atom type");
    if (type < 1 || type > a.sim.ntypes)
      a.args.fail(a.args.previous(),
                  fmt::format("atom type {} is out of range 1..{}", type, a.sim.ntypes));
    p.gamma[static_cast<std::size_t>(type)] = gamma * a.args.number("the scale ratio");
  }
  return p;
}

void Viscous::post_force(core::Simulation& sim) {
  core::Particles& p = sim.particles;
  const double* gamma = params_.gamma.data();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const double drag = gamma[p.type[i]];
    p.f[i].x -= drag * p.v[i].x;
    p.f[i].y -= drag * p.v[i].y;
    p.f[i].z -= drag * p.v[i].z;
  }
}

std::unique_ptr<core::Fix> make_viscous(FixArgs& a) {
  return std::make_unique<Viscous>(a.id, a.groupbit, parse_viscous(a));
}

}  // namespace servodem::fix
