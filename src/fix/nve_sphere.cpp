#include "fix/nve_sphere.h"

#include <fmt/format.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "contact/contact_law.h"
#include "fix/integrated_once.h"
#include "util/error.h"

namespace servodem::fix {

namespace {
// Solid sphere: I = 2/5 m r².
constexpr double inertia_factor = 0.4;

// a += s·b per component. With SSE2, x and y in one packed multiply and add (the same IEEE
// operations on each component, so the same bits) and z alone: the kick loop is issue-bound.
inline void add_scaled(Vec3& a, double s, const Vec3& b) {
#if defined(__SSE2__)
  const __m128d axy = _mm_loadu_pd(&a.x);
  const __m128d bxy = _mm_loadu_pd(&b.x);
  _mm_storeu_pd(&a.x, _mm_add_pd(axy, _mm_mul_pd(_mm_set1_pd(s), bxy)));
  a.z += s * b.z;
#else
  a += s * b;
#endif
}

template <bool AllGroup, bool Drift>
void kick(core::Particles& p, std::uint32_t groupbit, double dt) {
  const double dtf = 0.5 * dt;
  const std::size_t n = p.size();
  // Restrict-qualified so the stores do not make the compiler reload the other arrays.
  Vec3* __restrict x = p.x.data();
  Vec3* __restrict v = p.v.data();
  Vec3* __restrict omega = p.omega.data();
  const Vec3* __restrict f = p.f.data();
  const Vec3* __restrict torque = p.torque.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict mass = p.mass.data();
  const std::uint32_t* __restrict mask = p.mask.data();
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (!AllGroup) {
      if (!(mask[i] & groupbit)) continue;
    }
    const double m = mass[i];
    const double r = radius[i];
    double dtfm, dtirotate;
    contact::divide_pair(dtf, m, dtf, inertia_factor * r * r * m, dtfm, dtirotate);
    add_scaled(v[i], dtfm, f[i]);
    if constexpr (Drift) add_scaled(x[i], dt, v[i]);
    add_scaled(omega[i], dtirotate, torque[i]);
  }
}
}  // namespace

void NveSphere::init(core::Simulation& sim) {
  warn_if_integrated_twice(sim, *this);
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    if ((sim.particles.mask[i] & groupbit) && !(sim.particles.radius[i] > 0.0))
      setup_error(
          fmt::format("fix {} nve/sphere requires extended particles: particle {} has radius {}",
                      id, sim.particles.id[i], sim.particles.radius[i]),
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
