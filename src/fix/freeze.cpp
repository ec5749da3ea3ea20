#include "fix/freeze.h"

#include "util/error.h"

namespace servodem::fix {

void Freeze::init(core::Simulation& sim) {
  int count = 0;
  for (const auto& f : sim.fixes) count += f->style == "freeze";
  if (count > 1) setup_error("More than one fix freeze", defined_at);
}

void Freeze::post_force(core::Simulation& sim) {
  core::Particles& p = sim.particles;
  removed_ = Vec3{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    removed_ += p.f[i];
    p.f[i] = Vec3{};
    p.torque[i] = Vec3{};
  }
}

std::unique_ptr<core::Fix> make_freeze(FixArgs& a) {
  a.args.expect_end();
  return std::make_unique<Freeze>(a.id, a.groupbit);
}

}  // namespace servodem::fix
