#include "fix/setforce.h"

namespace servodem::fix {

SetforceParams parse_setforce(FixArgs& a) {
  SetforceParams p;
  const char* names[3] = {"the force fx", "the force fy", "the force fz"};
  for (int d = 0; d < 3; ++d) p.force[d] = parse_force_component(a.args, names[d], true);
  while (!a.args.done()) {
    a.args.choice("a setforce keyword", {"region"});
    p.region = parse_force_region(a, "setforce", p.region_span);
  }
  return p;
}

void Setforce::init(core::Simulation& sim) {
  resolve_force_components(sim, "setforce", params_.force, 3);
  region_ = find_force_region(sim, "setforce", params_.region, params_.region_span);
}

void Setforce::post_force(core::Simulation& sim) {
  evaluate_force_components(sim, params_.force, 3);
  core::Particles& p = sim.particles;
  const ForceComponent* c = params_.force;
  original_ = Vec3{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    if (region_ && !region_->inside(p.x[i])) continue;
    original_ += p.f[i];
    for (int d = 0; d < 3; ++d)
      if (c[d].kind != ForceComponent::Kind::none) p.f[i][d] = c[d].at(i);
  }
}

std::unique_ptr<core::Fix> make_setforce(FixArgs& a) {
  return std::make_unique<Setforce>(a.id, a.groupbit, parse_setforce(a));
}

}  // namespace servodem::fix
