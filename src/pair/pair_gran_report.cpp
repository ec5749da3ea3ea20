// PairGran::report_contacts: the touching pairs evaluated once more at output time, for
// compute pair/gran/local. It runs only when a local output asks, never inside the force pass.

#include <algorithm>
#include <cmath>

#include "contact/contact_law.h"
#include "pair/pair_gran.h"

namespace servodem::pair {

namespace {

template <class Law>
void report_pairs(core::Simulation& sim, const contact::ModelSettings& settings,
                  const contact::MaterialTable& materials, std::uint32_t freeze_bit,
                  const core::PairContactVisitor& visit) {
  const core::Particles& p = sim.particles;
  const core::ContactTable& table = sim.pair_contacts;
  constexpr int hs = Law::history_size;
  const bool periodic = sim.box.any_periodic();
  const int ntypes = materials.ntypes();
  const std::size_t n = std::min(p.size(), table.rows());
  double history[hs > 0 ? hs : 1];
  contact::ContactGeometry g;
  contact::ContactResult r;
  core::PairContactReport out;
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = p.radius[i];
    for (std::uint32_t k = table.offsets[i]; k < table.offsets[i + 1]; ++k) {
      const std::uint32_t j = table.partners[k];
      const Vec3 direct = p.x[i] - p.x[j];
      Vec3 d = direct;
      if (periodic) core::minimum_image(d, sim.box);
      const double rsq = norm2(d);
      const double radsum = ri + p.radius[j];
      if (rsq >= radsum * radsum) continue;
      // The masses too: epsd rolling reads them (they were missing here, so its reported
      // rolling torques were not the force pass's).
      contact::set_pair_geometry(g, d, rsq, ri, p.radius[j], p.mass[i], p.mass[j]);
      if (freeze_bit)
        g.m_eff = contact::frozen_meff(p.mass.data(), p.mask.data(), freeze_bit,
                                       static_cast<std::uint32_t>(i), j);
      g.v_rel = p.v[i] - p.v[j];
      g.omega_i = p.omega[i];
      g.omega_j = p.omega[j];
      // A copy: the law must see this step's history and leave the table as it is.
      if constexpr (hs > 0)
        std::copy_n(table.history.data() + static_cast<std::size_t>(k) * hs, hs, history);
      const contact::PairCoeffs& c = materials.data()[(p.type[i] - 1) * ntypes + (p.type[j] - 1)];
      Law::evaluate(settings, c, g, sim.dt, hs > 0 ? history : nullptr, false, r);
      out.i = static_cast<std::uint32_t>(i);
      out.j = j;
      out.force_i = r.force_i;
      out.torque_i = r.torque_i;
      out.history = hs > 0 ? history : nullptr;
      out.periodic = periodic && (d.x != direct.x || d.y != direct.y || d.z != direct.z);
      visit(out);
    }
  }
}

}  // namespace

bool PairGran::report_contacts(core::Simulation& sim, const core::PairContactVisitor& visit) {
  contact::with_contact_law<false>(params_.settings, [&]<class Law>() {
    report_pairs<Law>(sim, params_.settings, materials_, freeze_groupbit_, visit);
  });
  return true;
}

}  // namespace servodem::pair
