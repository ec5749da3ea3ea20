#include "fix/nve_sphere.h"

#include <fmt/format.h>

#include "util/error.h"

namespace servodem::fix {

namespace {
// Solid sphere: I = 2/5 m r².
constexpr double inertia_factor = 0.4;

template <bool AllGroup, bool Drift>
void kick(core::Particles& p, std::uint32_t groupbit, double dt) {
  const double dtf = 0.5 * dt;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (!AllGroup) {
      if (!(p.mask[i] & groupbit)) continue;
    }
    const double dtfm = dtf / p.mass[i];
    p.v[i] += dtfm * p.f[i];
    if constexpr (Drift) p.x[i] += dt * p.v[i];
    const double dtirotate = dtf / (inertia_factor * p.radius[i] * p.radius[i] * p.mass[i]);
    p.omega[i] += dtirotate * p.torque[i];
  }
}
}  // namespace

void NveSphere::init(core::Simulation& sim) {
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    if ((sim.particles.mask[i] & groupbit) && !(sim.particles.radius[i] > 0.0))
      setup_error(fmt::format("fix {} nve/sphere requires extended particles: particle {} has radius {}", id,
                              sim.particles.id[i], sim.particles.radius[i]),
                  defined_at);
}

void NveSphere::initial_integrate(core::Simulation& sim) {
  if (groupbit == 1u)
    kick<true, true>(sim.particles, groupbit, sim.dt);
  else
    kick<false, true>(sim.particles, groupbit, sim.dt);
}

void NveSphere::final_integrate(core::Simulation& sim) {
  if (groupbit == 1u)
    kick<true, false>(sim.particles, groupbit, sim.dt);
  else
    kick<false, false>(sim.particles, groupbit, sim.dt);
}

std::unique_ptr<core::Fix> make_nve_sphere(FixArgs& a) {
  if (a.args.accept("update")) a.args.choice("an update style", {"dipole"});
  a.args.expect_end();
  auto f = std::make_unique<NveSphere>(a.id, a.groupbit);
  return f;
}

}  // namespace servodem::fix
