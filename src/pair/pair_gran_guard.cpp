// PairGran::stop_at_bad_contact: the rare branch of the force pass's guard. The pass only
// flags that some contact is beyond the integrator's stability limit or overlaps by more than
// the smaller radius; this finds the worst one again and stops the run, naming it.

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "contact/contact_guard.h"
#include "contact/contact_law.h"
#include "pair/pair_gran.h"
#include "util/error.h"

namespace servodem::pair {

namespace {

struct BadContact {
  std::uint32_t i = 0, j = 0;
  double kn = 0, m_eff = 0, overlap = 0, radius = 0, vn = 0, dist = 0;
  double stiffness_excess = -1;  ///< kn·dt²/(4 m*) - 1 (> 0: unstable)
  double overlap_excess = -1;    ///< overlap / smaller radius - 1 (> 0: passing through)
};

template <class Law>
BadContact find_bad_contact(const core::Simulation& sim, const contact::ModelSettings& settings,
                            const contact::MaterialTable& materials, std::uint32_t freeze_bit,
                            bool passing) {
  const core::Particles& p = sim.particles;
  const core::ContactTable& table = sim.pair_contacts;
  constexpr int hs = Law::history_size;
  const bool periodic = sim.box.any_periodic();
  const int ntypes = materials.ntypes();
  const std::size_t n = std::min(p.size(), table.rows());
  double history[hs > 0 ? hs : 1];
  contact::ContactGeometry g;
  contact::ContactResult r;
  BadContact worst;
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = p.radius[i];
    for (std::uint32_t k = table.offsets[i]; k < table.offsets[i + 1]; ++k) {
      const std::uint32_t j = table.partners[k];
      Vec3 d = p.x[i] - p.x[j];
      if (periodic) core::minimum_image(d, sim.box);
      const double rsq = norm2(d);
      const double rj = p.radius[j];
      const double radsum = ri + rj;
      if (rsq >= radsum * radsum) continue;
      BadContact c;
      c.i = static_cast<std::uint32_t>(i);
      c.j = j;
      c.dist = std::sqrt(rsq);
      c.overlap = radsum - c.dist;
      c.radius = std::min(ri, rj);
      // As the pass's test: too deep only while closing in.
      const bool closing = dot(p.v[i] - p.v[j], d) < 0.0;
      c.overlap_excess = passing && closing ? c.overlap / c.radius - 1.0 : -1.0;
      c.m_eff = contact::frozen_meff(p.mass.data(), p.mask.data(), freeze_bit, c.i, j);
      if (c.dist > 0.0) {
        contact::set_pair_geometry(g, d, rsq, ri, rj, p.mass[i], p.mass[j]);
        g.m_eff = c.m_eff;
        g.v_rel = p.v[i] - p.v[j];
        g.omega_i = p.omega[i];
        g.omega_j = p.omega[j];
        if constexpr (hs > 0)
          std::copy_n(table.history.data() + static_cast<std::size_t>(k) * hs, hs, history);
        const contact::PairCoeffs& pc =
            materials.data()[(p.type[i] - 1) * ntypes + (p.type[j] - 1)];
        Law::evaluate(settings, pc, g, sim.dt, hs > 0 ? history : nullptr, false, r);
        c.kn = r.kn;
        c.vn = dot(g.v_rel, g.n);
        c.stiffness_excess = r.kn * sim.dt * sim.dt / (4.0 * c.m_eff) - 1.0;
      }
      // Passing through outranks instability: it is where an unstable contact ends.
      const auto rank = [](const BadContact& b) {
        return b.overlap_excess > 0 ? 1e300 + b.overlap_excess : b.stiffness_excess;
      };
      if (c.dist == 0.0 || rank(c) > rank(worst)) worst = c;
      if (c.dist == 0.0) return worst;
    }
  }
  return worst;
}

}  // namespace

void PairGran::stop_at_bad_contact(core::Simulation& sim, bool passing) const {
  BadContact b;
  contact::with_contact_law<false>(params_.settings, [&]<class Law>() {
    b = find_bad_contact<Law>(sim, params_.settings, materials_, freeze_groupbit_, passing);
  });
  const core::Particles& p = sim.particles;
  const auto id_i = p.id[b.i], id_j = p.id[b.j];
  if (b.dist == 0.0)
    runtime_error(fmt::format(
        "particles {} and {} are at the same centre at step {}: their contact has no defined "
        "normal (created at the same place?); move or delete one of them",
        id_i, id_j, sim.step));
  if (b.overlap_excess > 0.0)
    runtime_error(fmt::format(
        "particles {} and {} pass through each other at step {}: their overlap {:.6g} m is "
        "beyond the smaller radius {:.6g} m (centre distance {:.4g} m, normal speed {:.4g} m/s, "
        "time step {:.4g} s). The contact is too soft for the load or the impact speed, or the "
        "time step too large: use a stiffer material (youngsModulus), a smaller load or speed, "
        "or a smaller time step",
        id_i, id_j, sim.step, b.overlap, b.radius, b.dist, b.vn, sim.dt));
  runtime_error(fmt::format(
      "the contact of particles {} and {} is unstable at step {}: {}", id_i, id_j, sim.step,
      contact::unstable_contact_text(b.kn, b.m_eff, sim.dt, b.overlap, b.radius, b.vn)));
}

}  // namespace servodem::pair
