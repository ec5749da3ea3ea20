#include "fix/nve_limit.h"

#include <cmath>

#include "fix/integrated_once.h"

namespace servodem::fix {

NveLimitParams parse_nve_limit(FixArgs& a) {
  NveLimitParams p;
  p.radius_ratio =
      a.args.choice("'absolute' or 'radius_ratio'", {"absolute", "radius_ratio"}) == "radius_ratio";
  p.xmax = a.args.number(p.radius_ratio ? "the largest step as a ratio of the radius"
                                        : "the largest step in m");
  a.args.expect_end();
  return p;
}

void NveLimit::init(core::Simulation& sim) {
  count_ = 0;
  warn_if_integrated_twice(sim, *this);
}

void NveLimit::kick(core::Simulation& sim, bool drift) {
  core::Particles& p = sim.particles;
  const double dtv = sim.dt;
  const double dtf = 0.5 * sim.dt;
  const double vlimitsq = (params_.xmax / dtv) * (params_.xmax / dtv);  // [m^2/s^2] or [1/s^2]
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const double dtfm = dtf / p.mass[i];
    Vec3& v = p.v[i];
    v.x += dtfm * p.f[i].x;
    v.y += dtfm * p.f[i].y;
    v.z += dtfm * p.f[i].z;
    const double vsq = v.x * v.x + v.y * v.y + v.z * v.z;
    const double limit = params_.radius_ratio ? vlimitsq * (p.radius[i] * p.radius[i]) : vlimitsq;
    if (vsq > limit) {
      ++count_;
      const double scale = std::sqrt(limit / vsq);
      v.x *= scale;
      v.y *= scale;
      v.z *= scale;
    }
    if (drift) {
      p.x[i].x += dtv * v.x;
      p.x[i].y += dtv * v.y;
      p.x[i].z += dtv * v.z;
    }
  }
}

std::unique_ptr<core::Fix> make_nve_limit(FixArgs& a) {
  return std::make_unique<NveLimit>(a.id, a.groupbit, parse_nve_limit(a));
}

}  // namespace servodem::fix
